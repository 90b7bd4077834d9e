#include <simulator/app.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include <ar/marker_source.h>
#include <ar/pose_source.h>
#include <ar/replay_source.h>
#include <camera/camera.h>
#include <posing/joint_drag.h>

namespace posable::simulator {
namespace {

constexpr float free_camera_speed = 0.3f;   // metres per second at full key
constexpr float free_camera_turn = 1.0f;    // radians per second at full key

std::string tracking_text(const ar::Tracking& tracking) {
  std::string s = ar::to_string(tracking.state);
  if (tracking.reason != ar::TrackingReason::None) {
    s += std::string(" (") + ar::to_string(tracking.reason) + ")";
  }
  return s;
}

void copy_field(char* field, std::size_t size, const std::string& text) {
  std::snprintf(field, size, "%s", text.c_str());
}

}  // namespace

std::unique_ptr<App> App::create(const Config& config, render::Renderer::GetProcAddress get_proc,
                                 std::string& error) {
  std::unique_ptr<App> app(new App());
  app->config_ = config;
  app->renderer_ = render::Renderer::create(get_proc, error);
  if (!app->renderer_) return nullptr;

  if (config.resume) {
    error = app->session_.restore(config.state_file);
    if (!error.empty()) return nullptr;
  } else {
    error = app->session_.load_model(config.model, config.handles);
    if (!error.empty()) return nullptr;
  }
  app->session_.set_autosave(config.state_file);
  app->handle_slider_ = app->session_.handle_count();
  copy_field(app->model_field_, sizeof(app->model_field_), config.model);

  if (!config.marker.empty()) {
    const int dictionary = ar::dictionary_from_name(config.dictionary);
    if (dictionary < 0) {
      error = "unknown marker dictionary " + config.dictionary;
      return nullptr;
    }
    ar::MarkerOptions options;
    auto board = ar::read_marker_board(config.board, dictionary);
    if (!board) {
      error = board.message();
      return nullptr;
    }
    auto calibration = ar::read_calibration(config.calibration);
    if (!calibration) {
      error = calibration.message();
      return nullptr;
    }
    options.board = board.value();
    options.calibration = calibration.value();
    options.real_time = !config.headless;
    options.loop = true;
    const bool index = config.marker.find_first_not_of("0123456789") == std::string::npos;
    auto source = index ? ar::MarkerSource::open_camera(std::atoi(config.marker.c_str()), options)
                        : ar::MarkerSource::open_video(config.marker, options);
    if (!source) {
      error = source.message();
      return nullptr;
    }
    app->source_ = std::move(source.value());
  } else {
    std::string session = config.session;
    if (config.resume && !app->session_.view_state().replay_session.empty()) {
      session = app->session_.view_state().replay_session;
    }
    if (!session.empty()) {
      error = app->open_source(session);
      if (!error.empty()) return nullptr;
      if (config.resume && app->source_->playback() != nullptr) {
        app->source_->playback()->seek(app->session_.view_state().replay_seconds);
      }
    }
  }
  copy_field(app->session_field_, sizeof(app->session_field_), app->source_dir_);
  app->set_stepping(config.headless);
  app->placed_ = config.resume;
  error.clear();
  return app;
}

App::~App() = default;

std::string App::open_source(const std::string& session_dir) {
  ar::ReplayOptions options;
  options.format = ar::PixelFormat::Rgba8;
  options.real_time = !stepping_;
  options.loop = true;
  auto opened = ar::ReplaySource::open(session_dir, options);
  if (!opened) return opened.message();
  source_ = std::move(opened.value());
  source_dir_ = session_dir;
  have_frame_ = false;
  return {};
}

void App::set_stepping(bool stepping) {
  stepping_ = stepping;
  if (source_ && source_->playback() != nullptr) source_->playback()->set_real_time(!stepping);
}

void App::touch(const posing::TouchEvent& event) { touches_.push_back(event); }

void App::synthetic_frame(glm::ivec2 view_size) {
  // A still camera over an endless-looking ground plane, for a model without a session.
  frame_ = ar::CameraFrame{};
  frame_.index = 0;
  const float f = 0.9f * static_cast<float>(view_size.x);
  frame_.intrinsics = {f, f, 0.5f * static_cast<float>(view_size.x - 1),
                       0.5f * static_cast<float>(view_size.y - 1), view_size.x, view_size.y};
  frame_.camera_to_world = glm::inverse(
      glm::lookAt(glm::vec3(0.0f, 0.22f, 0.5f), glm::vec3(0.0f, 0.07f, 0.0f), glm::vec3(0, 1, 0)));
  frame_.tracking.state = ar::TrackingState::Normal;
  last_pose_ = frame_.camera_to_world;
  ever_tracked_ = true;
  ar::Plane plane;
  plane.extent = {4.0f, 4.0f};
  frame_.planes.push_back(plane);
  have_frame_ = true;
}

camera::Camera App::camera(const FrameInput& input) const {
  camera::Camera camera;
  camera.camera_to_world = free_camera_ ? free_pose_ : frame_.camera_to_world;
  camera.intrinsics = frame_.intrinsics;
  camera.display.view_size = input.view_size;
  camera.pixels_per_mm = input.pixels_per_mm;
  return camera;
}

void App::update_free_camera(const FrameInput& input, double dt) {
  if (!free_camera_) return;
  const float step = free_camera_speed * static_cast<float>(dt);
  const float turn = free_camera_turn * static_cast<float>(dt);
  glm::mat4 pose = free_pose_;
  pose = glm::translate(pose, input.move * step);
  // Yaw about the world's up through the camera, pitch about the camera's own X.
  const glm::vec3 position(pose[3]);
  glm::mat4 rotation = glm::mat4(glm::mat3(pose));
  rotation = glm::rotate(glm::mat4(1.0f), input.turn.x * turn, glm::vec3(0, 1, 0)) * rotation;
  rotation = rotation * glm::rotate(glm::mat4(1.0f), input.turn.y * turn, glm::vec3(1, 0, 0));
  rotation[3] = glm::vec4(position, 1.0f);
  free_pose_ = rotation;
}

void App::upload_if_changed() {
  if (session_.model_version() != uploaded_model_) {
    if (std::string error = renderer_->upload(session_.model()); !error.empty()) message_ = error;
    uploaded_model_ = session_.model_version();
    uploaded_pose_ = ~std::uint64_t{0};
  }
  if (session_.rigged() && session_.poser().pose_version() != uploaded_pose_) {
    if (std::string error = renderer_->set_palette(session_.poser().palette()); !error.empty()) {
      message_ = error;
    }
    uploaded_pose_ = session_.poser().pose_version();
  }
}

void App::apply_touches(const posing::GestureView& view, const camera::DisplayTransform& display) {
  for (const posing::TouchEvent& event : touches_) {
    if (place_tool_) {
      if (event.phase == posing::TouchPhase::Began || event.phase == posing::TouchPhase::Moved) {
        ar::CameraFrame hit_frame = frame_;
        hit_frame.camera_to_world = view.camera.camera_to_world;
        session_.place_at(hit_frame, display, event.position);
      }
    } else {
      session_.touch(event, view);
    }
  }
  touches_.clear();
}

void App::fill_report(const posing::GestureView& view) {
  report_.source_frame = frame_.index;
  report_.replay_seconds =
      source_ && source_->playback() != nullptr ? source_->playback()->position() : 0.0;
  report_.tracking = free_camera_ ? "free camera" : tracking_text(frame_.tracking);
  report_.rigged = session_.rigged();
  report_.selected = session_.poser().selected();
  report_.pose_version = session_.poser().pose_version();
  report_.handle_pixels.clear();
  if (!session_.rigged()) return;
  const auto& globals = session_.poser().globals();
  for (std::size_t j = 0; j < globals.size(); ++j) {
    const glm::vec3 world =
        posing::joint_world_position(globals, view.model_to_world, static_cast<int>(j));
    const glm::vec3 p = camera::project_to_view(view.camera, world);
    report_.handle_pixels.emplace_back(p.x, p.y);
    if (static_cast<int>(j) == report_.selected) {
      report_.selected_pixel = {p.x, p.y};
      report_.selected_depth = p.z;
    }
  }
}

void App::frame(const FrameInput& input) {
  const auto start = std::chrono::steady_clock::now();
  const double dt = last_time_ < 0.0 ? 0.0 : std::max(0.0, input.time - last_time_);
  last_time_ = input.time;

  // The camera frame: the next from the source (unless paused), or a still synthetic one.
  if (source_) {
    const bool advance = !paused_ || step_once_ || !have_frame_;
    if (advance) {
      const bool real_time = !stepping_ && !step_once_;
      if (step_once_ && source_->playback() != nullptr) source_->playback()->set_real_time(false);
      ar::CameraFrame next;
      const ar::Update update = source_->update(next);
      if (update.status == ar::FrameStatus::NewFrame) {
        frame_ = std::move(next);
        have_frame_ = true;
        // A frame without a pose keeps the last known camera, so nothing jumps to the origin.
        if (frame_.tracking.has_pose()) {
          last_pose_ = frame_.camera_to_world;
          ever_tracked_ = true;
        } else {
          frame_.camera_to_world = last_pose_;
        }
      } else if (update.status == ar::FrameStatus::Failed) {
        message_ = update.message;
      }
      if (step_once_ && source_->playback() != nullptr) {
        source_->playback()->set_real_time(real_time || !stepping_);
      }
      step_once_ = false;
    }
  }
  if (!have_frame_) synthetic_frame(input.view_size);
  if (!placed_ && !frame_.planes.empty()) {
    // First sight of the ground: stand the model at the centre of the first plane.
    editor::Placement placement = session_.placement();
    placement.position = glm::vec3(frame_.planes.front().center_to_world[3]);
    session_.set_placement(placement);
    placed_ = true;
  }
  if (!free_camera_) free_pose_ = frame_.camera_to_world;
  update_free_camera(input, dt);

  session_.poll();
  posing::GestureView view;
  view.camera = camera(input);
  view.model_to_world = session_.model_to_world();
  view.tracking_normal = free_camera_ || frame_.tracking.state == ar::TrackingState::Normal;
  apply_touches(view, view.camera.display);
  session_.frame(view);
  view.model_to_world = session_.model_to_world();
  upload_if_changed();

  editor::ViewState state;
  state.replay_session = source_dir_;
  state.replay_seconds =
      source_ && source_->playback() != nullptr ? source_->playback()->position() : 0.0;
  state.free_camera = free_camera_;
  state.camera_to_world = view.camera.camera_to_world;
  session_.set_view_state(state);

  render::FrameParams params;
  params.camera = view.camera;
  params.model_to_world = view.model_to_world;
  params.draw_model = ever_tracked_ || free_camera_;
  if (!frame_.image.empty() && frame_.image.stride == frame_.image.width * frame_.image.channels()) {
    params.background = render::ImageView{frame_.image.data(), frame_.image.width,
                                          frame_.image.height, frame_.image.channels()};
  }
  if (frame_.light.valid) {
    params.light.intensity = frame_.light.ambient_intensity;
    params.light.color = frame_.light.color;
  }
  if (!frame_.planes.empty()) {
    const glm::mat4& plane = frame_.planes.front().center_to_world;
    params.plane = render::GroundPlane{glm::vec3(plane[3]), glm::normalize(glm::vec3(plane[1]))};
  }
  const bool rigged = session_.rigged();
  params.shade = rigged ? shade_ : render::ShadeMode::Lit;
  params.heat_joint = std::max(0, session_.poser().selected());
  params.draw_handles = rigged && draw_handles_ && params.draw_model;
  params.pose_mode = rigged && draw_handles_;
  params.selected_handle = session_.poser().selected();
  renderer_->draw(params);

  if (!screenshot_path_.empty()) {
    std::vector<std::uint8_t> rgba;
    screenshot_error_ = renderer_->draw_to_image(params, rgba);
    if (screenshot_error_.empty()) {
      screenshot_error_ =
          render::write_png(screenshot_path_, rgba, input.view_size.x, input.view_size.y);
    }
    message_ = screenshot_error_.empty() ? "saved " + screenshot_path_ : screenshot_error_;
    screenshot_path_.clear();
  }

  fill_report(view);
  if (input.panel) build_panel();
  report_.draw_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::string App::command(const std::string& verb, const std::string& text, double number,
                         bool flag, glm::vec2 position) {
  if (verb == "mode") {
    session_.set_mode(text == "rotate" ? posing::DragMode::Rotate : posing::DragMode::Translate);
  } else if (verb == "handles") {
    session_.set_handle_count(static_cast<int>(number));
    handle_slider_ = static_cast<int>(number);
  } else if (verb == "undo") {
    session_.undo();
  } else if (verb == "redo") {
    session_.redo();
  } else if (verb == "reset") {
    session_.reset_pose();
  } else if (verb == "commit") {
    return session_.commit();
  } else if (verb == "play") {
    paused_ = false;
    if (source_ && source_->playback() != nullptr) source_->playback()->set_paused(false);
  } else if (verb == "pause") {
    paused_ = true;
    if (source_ && source_->playback() != nullptr) source_->playback()->set_paused(true);
  } else if (verb == "step") {
    step_once_ = true;
  } else if (verb == "seek") {
    if (!source_ || source_->playback() == nullptr) return "seek: no recorded session to seek in";
    source_->playback()->seek(number);
    step_once_ = true;
  } else if (verb == "place") {
    ar::CameraFrame hit_frame = frame_;
    hit_frame.camera_to_world = free_camera_ ? free_pose_ : frame_.camera_to_world;
    const glm::ivec2 size = config_.size;
    if (!session_.place_at(hit_frame, camera::DisplayTransform{size, 0}, position)) {
      return "place: no plane under that point";
    }
  } else if (verb == "export") {
    const std::string error =
        session_.export_glb(text, flag ? editor::ExportKind::Baked : editor::ExportKind::Skinned);
    message_ = error.empty() ? "exported " + text : error;
    return error;
  } else if (verb == "screenshot") {
    request_screenshot(text);
  } else {
    return "unknown command " + verb;
  }
  return {};
}

void App::shutdown() {
  if (session_.has_model() && !session_.autosave_path().empty()) {
    if (std::string error = session_.save(session_.autosave_path()); !error.empty()) {
      std::fprintf(stderr, "posable: %s\n", error.c_str());
    }
  }
}

}  // namespace posable::simulator
