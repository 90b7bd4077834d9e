#include <simulator/desktop.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <imgui.h>
#include <glm/gtc/matrix_transform.hpp>

#include <ar/marker_source.h>
#include <ar/replay_source.h>
#include <editor/session_file.h>

namespace posable::simulator {
namespace fs = std::filesystem;
namespace {

constexpr float free_camera_speed = 0.3f;  // metres per second at full key
constexpr float free_camera_turn = 1.0f;   // radians per second at full key

// A 6.1-inch phone: 1170 x 2532 pixels at 460 pixels per inch, with a notch at the top and a home
// bar at the bottom (pixels, portrait).
constexpr float phone_short_side = 1170.0f;
constexpr float phone_pixels_per_mm = 460.0f / 25.4f;
constexpr float phone_notch = 141.0f;
constexpr float phone_home_bar = 102.0f;

struct OpenedSource {
  std::unique_ptr<ar::PoseSource> source;
  std::string folder;
  std::string error;
};

OpenedSource open_replay(const std::string& folder, bool real_time) {
  ar::ReplayOptions options;
  options.format = ar::PixelFormat::Rgba8;
  options.real_time = real_time;
  options.loop = true;
  auto opened = ar::ReplaySource::open(folder, options);
  if (!opened) return {nullptr, {}, opened.message()};
  return {std::move(opened.value()), folder, {}};
}

OpenedSource open_marker(const Config& config) {
  const int dictionary = ar::dictionary_from_name(config.dictionary);
  if (dictionary < 0) return {nullptr, {}, "unknown marker dictionary " + config.dictionary};
  auto board = ar::read_marker_board(config.board, dictionary);
  if (!board) return {nullptr, {}, board.message()};
  auto calibration = ar::read_calibration(config.calibration);
  if (!calibration) return {nullptr, {}, calibration.message()};
  ar::MarkerOptions options;
  options.board = board.value();
  options.calibration = calibration.value();
  options.real_time = !config.headless;
  options.loop = true;
  const bool index = config.marker.find_first_not_of("0123456789") == std::string::npos;
  auto source = index ? ar::MarkerSource::open_camera(std::atoi(config.marker.c_str()), options)
                      : ar::MarkerSource::open_video(config.marker, options);
  if (!source) return {nullptr, {}, source.message()};
  return {std::move(source.value()), {}, {}};
}

std::vector<std::string> bundled_sessions() {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(asset_dir()) / "sessions", ec)) {
    if (fs::is_regular_file(entry.path() / "session.json", ec)) found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

app::FrameInput phone_input(glm::ivec2 view_size) {
  app::FrameInput input;
  input.view_size = view_size;
  // A view of another size shows the phone scaled to it: at its short side's share of the
  // phone's, so that a desktop window lays out what the phone's screen would, only smaller.
  const float short_side = static_cast<float>(std::max(1, std::min(view_size.x, view_size.y)));
  const float scale = short_side / phone_short_side;
  input.pixels_per_mm = phone_pixels_per_mm * scale;
  const float notch = phone_notch * scale;
  const float home_bar = phone_home_bar * scale;
  if (view_size.y >= view_size.x) {
    input.safe_area = {notch, 0.0f, home_bar, 0.0f};
  } else {
    input.safe_area = {0.0f, notch, 0.6f * home_bar, notch};
  }
  return input;
}

std::unique_ptr<Desktop> Desktop::create(const Config& config,
                                         render::Renderer::GetProcAddress get_proc,
                                         std::string& error) {
  std::unique_ptr<Desktop> desktop(new Desktop());
  desktop->config_ = config;
  desktop->sessions_ = bundled_sessions();

  // Resuming replays the recorded session the saved one was made over, from where it was.
  std::string session = config.session;
  double seek = -1.0;
  if (config.resume && config.marker.empty()) {
    editor::SessionState saved;
    const std::string file = (fs::path(config.state_dir) / "session.json").string();
    if (std::string e = editor::load_session_file(file, saved); !e.empty()) {
      error = e;
      return nullptr;
    }
    if (!saved.view.replay_session.empty()) {
      session = saved.view.replay_session;
      seek = saved.view.replay_seconds;
    }
  }
  OpenedSource opened;
  if (!config.marker.empty()) {
    opened = open_marker(config);
  } else if (!session.empty()) {
    opened = open_replay(session, !config.headless);
  }
  if (!opened.error.empty()) {
    error = opened.error;
    return nullptr;
  }
  if (seek >= 0.0 && opened.source && opened.source->playback() != nullptr) {
    opened.source->playback()->seek(seek);
  }

  app::Host host;
  host.source = std::move(opened.source);
  host.source_folder = opened.folder;
  host.get_proc = get_proc;
  host.asset_dir = asset_dir();
  host.state_dir = config.state_dir;
  host.export_dir = config.headless && !config.out.empty() ? config.out : ".";
  host.model_dirs = {"."};
  Desktop* self = desktop.get();
  host.extra_panel = [self] { self->extra_panel(); };
  app::Options options;
  options.model = config.model;
  options.handles = config.handles;
  options.resume = config.resume;
  desktop->app_ = app::App::create(std::move(host), options, error);
  if (!desktop->app_) return nullptr;
  desktop->app_->set_stepping(config.headless);
  return desktop;
}

std::string Desktop::open_session(const std::string& folder) {
  OpenedSource opened = open_replay(folder, !config_.headless);
  if (!opened.error.empty()) return opened.error;
  app_->set_source(std::move(opened.source), opened.folder);
  return {};
}

void Desktop::set_free_camera(bool on) {
  if (on && !free_camera_) {
    have_free_pose_ = false;  // starts where the camera is
    (void)app_->command(app::command::Pause{});
  }
  free_camera_ = on;
}

void Desktop::frame(app::FrameInput input, const DeviceMotion& motion) {
  const double dt = last_time_ < 0.0 ? 0.0 : std::max(0.0, input.time - last_time_);
  last_time_ = input.time;
  if (free_camera_) {
    if (!have_free_pose_) {
      free_pose_ = app_->session().view_state().camera_to_world;
      have_free_pose_ = true;
    }
    const float step = free_camera_speed * static_cast<float>(dt);
    const float turn = free_camera_turn * static_cast<float>(dt);
    glm::mat4 pose = glm::translate(free_pose_, motion.move * step);
    // Yaw about the world's up through the camera, pitch about the camera's own X.
    const glm::vec3 position(pose[3]);
    glm::mat4 rotation = glm::mat4(glm::mat3(pose));
    rotation = glm::rotate(glm::mat4(1.0f), motion.turn.x * turn, glm::vec3(0, 1, 0)) * rotation;
    rotation = rotation * glm::rotate(glm::mat4(1.0f), motion.turn.y * turn, glm::vec3(1, 0, 0));
    rotation[3] = glm::vec4(position, 1.0f);
    free_pose_ = rotation;
    input.camera_override = free_pose_;
  }
  app_->frame(input);
}

void Desktop::extra_panel() {
  bool free = free_camera_;
  if (ImGui::Checkbox("Free camera (WASD QE, arrows)", &free)) set_free_camera(free);
  for (const std::string& folder : sessions_) {
    const std::string label = "Replay " + fs::path(folder).filename().string();
    if (ImGui::Button(label.c_str(), ImVec2(-1.0f, 0.0f))) {
      const std::string error = open_session(folder);
      app_->show_message(error.empty() ? "replaying " + folder : error);
    }
  }
}

}  // namespace posable::simulator
