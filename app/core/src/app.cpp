#include <app/app.h>
#include <ar/hit_test.h>
#include <ar/pose_source.h>
#include <ar/yuv.h>
#include <camera/camera.h>
#include <posing/joint_drag.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>

#include "free_view.h"
#include "ui.h"

namespace posable::app {
namespace fs = std::filesystem;
namespace {

constexpr const char* state_file_name = "session.json";
constexpr const char* default_model_file = "models/trex.glb";
constexpr const char* font_file = "fonts/DejaVuSans.ttf";

std::string tracking_text(const ar::Tracking& tracking) {
  std::string s = ar::to_string(tracking.state);
  if (tracking.reason != ar::TrackingReason::None) {
    s += std::string(" (") + ar::to_string(tracking.reason) + ")";
  }
  return s;
}

}  // namespace

App::App() = default;
App::~App() = default;

std::unique_ptr<App> App::create(Host host, const Options& options, std::string& error) {
  if (host.get_proc == nullptr) {
    error = "the platform gave no GL loader";
    return nullptr;
  }
  if (host.state_dir.empty()) {
    error = "the platform gave no folder to keep the session in";
    return nullptr;
  }
  std::unique_ptr<App> app(new App());
  app->host_ = std::move(host);
  app->renderer_ = render::Renderer::create(app->host_.get_proc, error);
  if (!app->renderer_) return nullptr;
  app->ui_ = std::make_unique<Ui>((fs::path(app->host_.asset_dir) / font_file).string());

  app->handle_slider_ = options.handles;
  if (options.resume) {
    app->session_.open_saved(app->state_file());
  } else {
    const std::string model = options.model.empty()
                                  ? (fs::path(app->host_.asset_dir) / default_model_file).string()
                                  : options.model;
    app->session_.open_model(model, options.handles);
  }
  app->session_.set_autosave(app->state_file());
  error.clear();
  return app;
}

std::string App::state_file() const {
  return (fs::path(host_.state_dir) / state_file_name).string();
}

void App::set_source(std::unique_ptr<ar::PoseSource> source, std::string folder) {
  host_.source = std::move(source);
  host_.source_folder = std::move(folder);
  have_frame_ = false;
  set_stepping(stepping_);
}

void App::set_stepping(bool stepping) {
  stepping_ = stepping;
  if (host_.source && host_.source->playback() != nullptr) {
    host_.source->playback()->set_real_time(!stepping);
  }
}

void App::touch(const posing::TouchEvent& event) { touches_.push_back(event); }

void App::synthetic_frame(glm::ivec2 view_size) {
  // A still camera over an endless-looking ground plane, for a model without a camera.
  frame_ = ar::CameraFrame{};
  frame_.index = 0;
  const float f = 0.9f * static_cast<float>(view_size.x);
  frame_.intrinsics = {f,
                       f,
                       0.5f * static_cast<float>(view_size.x - 1),
                       0.5f * static_cast<float>(view_size.y - 1),
                       view_size.x,
                       view_size.y};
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

void App::next_camera_frame() {
  ar::PoseSource* source = host_.source.get();
  if (source == nullptr) return;
  const bool advance = !paused_ || step_once_ || !have_frame_;
  if (!advance) return;
  ar::Playback* playback = source->playback();
  if (step_once_ && playback != nullptr) playback->set_real_time(false);
  ar::CameraFrame next;
  const ar::Update update = source->update(next);
  if (update.status == ar::FrameStatus::NewFrame) {
    frame_ = std::move(next);
    have_frame_ = true;
    // A frame without a pose keeps the last known camera, so nothing jumps to the origin.
    if (frame_.tracking.has_pose()) {
      last_pose_ = frame_.camera_to_world;
      ever_tracked_ |= frame_.tracking.state == ar::TrackingState::Normal;
    } else {
      frame_.camera_to_world = last_pose_;
    }
  } else if (update.status == ar::FrameStatus::Failed) {
    message_ = update.message;
  }
  if (step_once_ && playback != nullptr) playback->set_real_time(!stepping_);
  step_once_ = false;
}

camera::Camera App::camera(const FrameInput& input) const {
  camera::Camera camera;
  camera.camera_to_world = input.camera_override ? *input.camera_override : frame_.camera_to_world;
  camera.intrinsics = frame_.intrinsics;
  camera.display.view_size = input.view_size;
  camera.display.rotation_degrees = input.display_rotation;
  camera.pixels_per_mm = input.pixels_per_mm;
  return camera;
}

void App::log(const std::string& line) const {
  if (host_.log) {
    host_.log(line);
  } else {
    std::fprintf(stderr, "posable: %s\n", line.c_str());
  }
}

void App::upload_if_changed() {
  if (!session_.has_model()) return;
  if (session_.model_version() != uploaded_model_) {
    // A new rig (or model): its details go to the log, the panel says what to do about them.
    const editor::RigStatus status = session_.rig_status();
    if (session_.rigged()) {
      const rigging::RigReport& r = status.report;
      log("rigged " + session_.model_path() + " at " + std::to_string(r.handles) + " handles (" +
          std::to_string(r.weights.unseen_vertices) + " of " +
          std::to_string(status.welded_vertices) +
          " vertices see no bone; mean weight dropped by "
          "the 8-influence limit " +
          std::to_string(r.weights.mean_dropped) + ")");
      for (const std::string& note : r.notes) log(note);
    }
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

void App::route_touches(const posing::GestureView& view, bool ui_shown) {
  for (const posing::TouchEvent& event : touches_) {
    // A finger that lands on the panel belongs to it until it lifts; posing never sees it.
    if (event.phase == posing::TouchPhase::Began && ui_touch_ < 0 && ui_shown &&
        ui_->hit(event.position)) {
      ui_touch_ = event.id;
    }
    if (event.id == ui_touch_) {
      ui_->touch(event);
      if (event.phase == posing::TouchPhase::Ended ||
          event.phase == posing::TouchPhase::Cancelled) {
        ui_touch_ = -1;
      }
      continue;
    }
    if (placement_tool_ || placing_.active()) {
      place_touch(event, view);
    } else {
      session_.touch(event, view);
    }
  }
  touches_.clear();
}

void App::place_touch(const posing::TouchEvent& event, const posing::GestureView& view) {
  const bool was_active = placing_.active();
  const posing::PlacementChange change = placing_.touch(event);
  auto ground_under = [&](glm::vec2 pixel) {
    return ar::hit_test(frame_.planes, camera::view_ray(view.camera, pixel));
  };
  using Kind = posing::PlacementChange::Kind;
  switch (change.kind) {
    case Kind::None:
      break;
    case Kind::Start:
      if (!was_active) gesture_start_ = session_.placement();
      stretch_start_ = session_.placement();
      stretch_anchor_.reset();
      if (const auto hit = ground_under(event.position)) stretch_anchor_ = hit->position;
      session_.hold_autosave(true);
      break;
    case Kind::Drag:
      if (const auto hit = ground_under(change.to); hit && stretch_anchor_) {
        editor::Placement placement = stretch_start_;
        placement.position = stretch_start_.position + (hit->position - *stretch_anchor_);
        session_.set_placement(placement);
      }
      break;
    case Kind::Pinch: {
      editor::Placement placement = stretch_start_;
      placement.scale = stretch_start_.scale * std::clamp(change.scale, 0.05f, 20.0f);
      // Counter-clockwise on the screen is counter-clockwise from above when the camera looks
      // down at the ground, as it does over a table.
      const glm::vec3 forward = -glm::vec3(view.camera.camera_to_world[2]);
      placement.yaw = stretch_start_.yaw + (forward.y <= 0.0f ? change.turn : -change.turn);
      session_.set_placement(placement);
      break;
    }
    case Kind::Cancel:
      session_.set_placement(gesture_start_);
      [[fallthrough]];
    case Kind::End:
      session_.hold_autosave(false);
      placed_ = true;
      break;
  }
}

void App::fill_report(const posing::GestureView& view) {
  ar::PoseSource* source = host_.source.get();
  report_.source_frame = frame_.index;
  report_.replay_seconds =
      source != nullptr && source->playback() != nullptr ? source->playback()->position() : 0.0;
  report_.tracking = tracking_text(frame_.tracking);
  report_.rigged = session_.rigged();
  report_.selected = session_.poser().selected();
  report_.pose_version = session_.poser().pose_version();
  report_.handle_pixels.clear();
  report_.model_shown = false;
  if (session_.has_model() && ever_tracked_) {
    const auto [lo, hi] = session_.model().bounds();
    glm::vec2 a(1e30f), b(-1e30f);
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
      const glm::vec3 world(view.model_to_world * glm::vec4(corner, 1.0f));
      const glm::vec3 p = camera::project_to_view(view.camera, world);
      a = glm::min(a, glm::vec2(p));
      b = glm::max(b, glm::vec2(p));
    }
    report_.model_rect = {a.x, a.y, b.x, b.y};
    report_.model_shown = true;
  }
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
  view_size_ = input.view_size;
  display_rotation_ = input.display_rotation;
  if (!renderer_) return;  // between surface_lost() and surface_created()

  next_camera_frame();
  if (!have_frame_) synthetic_frame(input.view_size);
  session_.poll();
  if (session_.opened() != seen_opened_) {
    // A newly opened model stands on the ground once it is seen; a resumed one where it was.
    seen_opened_ = session_.opened();
    placed_ = session_.placement_restored();
    handle_slider_ = session_.handle_count();
  }
  posing::GestureView view;
  view.camera = camera(input);
  view.model_to_world = session_.model_to_world();
  view.tracking_normal =
      input.camera_override.has_value() || frame_.tracking.state == ar::TrackingState::Normal;
  route_touches(view, input.show_ui);

  const render::UiDrawing* ui = nullptr;
  if (input.show_ui) {
    ui_->begin_frame(*renderer_, input, dt);
    build_panel(input);
    ui = &ui_->end_frame();
    session_.hold_autosave(ui_->interacting() || placing_.active());
    report_.ui_controls = ui_->controls();
    report_.ui_windows = ui_->windows();
  } else {
    report_.ui_controls.clear();
    report_.ui_windows.clear();
  }

  if (!placed_ && session_.has_model() && !frame_.planes.empty() &&
      frame_.tracking.state == ar::TrackingState::Normal) {
    // First sight of the ground, once the panel is laid out: stand the model where the middle of
    // the view that the panel leaves free meets a plane (else as near there as the first plane
    // reaches), facing the camera and sized to the free part of the view.
    const glm::vec4 free =
        free_view_rect(glm::vec2(input.view_size), input.safe_area,
                       input.show_ui ? report_.ui_windows : std::vector<glm::vec4>{});
    const glm::vec2 aim(0.5f * (free.x + free.z), 0.5f * (free.y + free.w));
    const camera::Ray ray = camera::view_ray(view.camera, aim);
    const std::optional<ar::HitResult> hit = ar::hit_test(frame_.planes, ray);
    const glm::vec3 ground = hit ? hit->position : nearest_on_plane(frame_.planes.front(), ray);
    session_.set_placement(editor::placement_in_view(session_.model(), ground, view.camera,
                                                     glm::vec2(free.z - free.x, free.w - free.y)));
    placed_ = true;
    view.model_to_world = session_.model_to_world();
  }

  session_.frame(view);
  view.model_to_world = session_.model_to_world();
  upload_if_changed();

  ar::PoseSource* source = host_.source.get();
  editor::ViewState state;
  state.replay_session = host_.source_folder;
  state.replay_seconds =
      source != nullptr && source->playback() != nullptr ? source->playback()->position() : 0.0;
  state.free_camera = input.camera_override.has_value();
  state.camera_to_world = view.camera.camera_to_world;
  session_.set_view_state(state);

  render::FrameParams params;
  params.camera = view.camera;
  params.model_to_world = view.model_to_world;
  params.draw_model = session_.has_model() && (ever_tracked_ || input.camera_override);
  if (!frame_.yuv.empty()) {
    // A phone's YCbCr planes go to the GPU as they are; the shader makes them RGB.
    const ar::YuvImage& yuv = frame_.yuv;
    auto plane = [](const ar::ImagePlane& p) {
      return render::YuvView::Plane{p.data, p.width, p.height, p.row_stride, p.pixel_stride};
    };
    const render::YuvView planes{plane(yuv.y), plane(yuv.cb), plane(yuv.cr),
                                 yuv.range == ar::YuvRange::Full,
                                 yuv.matrix == ar::YuvMatrix::Bt709};
    if (render::can_draw_yuv(planes)) {
      params.background_yuv = planes;
    } else if (frame_.image.empty()) {
      // A layout the GPU path does not take: converted once on the CPU, kept with the frame.
      std::string error;
      frame_.image = ar::yuv_to_rgba(yuv, &error);
      if (!error.empty()) message_ = error;
    }
  }
  if (!frame_.image.empty()) {
    params.background =
        render::ImageView{frame_.image.data(), frame_.image.width, frame_.image.height,
                          frame_.image.channels(), frame_.image.stride};
  }
  if (input.camera_texture != 0 && frame_.texture_corners && renderer_->can_draw_camera_texture()) {
    // A phone's camera texture, sampled where the platform shows it: nothing crosses the CPU.
    params.camera_texture = render::CameraTexture{input.camera_texture, *frame_.texture_corners};
  }
  if (frame_.light.valid) {
    params.light.intensity = frame_.light.ambient_intensity;
    params.light.color = frame_.light.color;
  }
  if (!frame_.planes.empty() && session_.has_model()) {
    const glm::mat4& plane = frame_.planes.front().center_to_world;
    params.plane = render::GroundPlane{glm::vec3(plane[3]), glm::normalize(glm::vec3(plane[1]))};
  }
  const bool rigged = session_.rigged();
  params.shade = rigged ? shade_ : render::ShadeMode::Lit;
  params.heat_joint = std::max(0, session_.poser().selected());
  params.draw_handles = rigged && draw_handles_ && params.draw_model;
  params.pose_mode = rigged && draw_handles_;
  params.selected_handle = session_.poser().selected();
  params.ui = ui;
  renderer_->draw(params);

  if (!screenshot_path_.empty()) {
    if (!screenshot_ui_) params.ui = nullptr;
    screenshot(params, screenshot_path_);
    screenshot_path_.clear();
  }

  fill_report(view);
  report_.draw_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void App::screenshot(const render::FrameParams& params, const std::string& path) {
  auto rgba = std::make_shared<std::vector<std::uint8_t>>();
  if (std::string error = renderer_->draw_to_image(params, *rgba); !error.empty()) {
    message_ = error;
    return;
  }
  const glm::ivec2 size = params.camera.display.view_size;
  // Encoding and writing the PNG wait for nothing on the GL thread.
  session_.io().post([this, rgba, size, path]() -> editor::IoWorker::Completion {
    const std::string error = render::write_png(path, *rgba, size.x, size.y);
    return [this, error, path] { message_ = error.empty() ? "saved " + path : error; };
  });
}

std::string App::new_export_path(const char* suffix, const char* extension) {
  const std::string stem = session_.model_path().empty()
                               ? std::string("posable")
                               : fs::path(session_.model_path()).stem().string();
  const fs::path dir = host_.export_dir.empty() ? fs::path(".") : fs::path(host_.export_dir);
  std::error_code ec;
  for (int n = 1;; ++n) {
    std::string name = stem;
    name += suffix;
    if (n > 1) name.append("-").append(std::to_string(n));
    name += extension;
    std::string path = (dir / name).string();
    if (!fs::exists(path, ec) && handed_out_.insert(path).second) return path;
  }
}

void App::pause() {
  if (host_.source && host_.source->playback() != nullptr)
    host_.source->playback()->set_paused(true);
  if (session_.has_model()) {
    if (std::string error = session_.save(state_file()); !error.empty()) {
      log(error);
    }
  }
}

void App::resume() {
  if (host_.source && host_.source->playback() != nullptr && !paused_) {
    host_.source->playback()->set_paused(false);
  }
  last_time_ = -1.0;
}

void App::surface_lost() {
  if (renderer_) renderer_->abandon();
  renderer_.reset();
  ui_->renderer_lost();
}

std::string App::surface_created(render::Renderer::GetProcAddress get_proc) {
  std::string error;
  host_.get_proc = get_proc;
  renderer_ = render::Renderer::create(get_proc, error);
  if (!renderer_) return error;
  ui_->renderer_lost();
  uploaded_model_ = 0;
  uploaded_pose_ = ~std::uint64_t{0};
  return {};
}

void App::shutdown() {
  if (session_.has_model()) {
    if (std::string error = session_.save(state_file()); !error.empty()) log(error);
  }
  session_.io().wait_idle();
}

}  // namespace posable::app
