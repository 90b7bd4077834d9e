#pragma once
// What a platform hands the app core: at creation, the camera and the places it may read and
// write; every frame, the view and its density. The platform (platform/: GLFW on the desktop,
// NativeActivity on Android, a UIKit view controller on iOS) fills these and knows the OS; the
// core never does.
//
// Thread-safe: plain data.

#include <ar/pose_source.h>
#include <render/renderer.h>

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace posable::app {

struct Host {
  /// The camera: ARKit or ARCore on a phone, a replayed session or a marker board on the
  /// desktop, or any other PoseSource. Null: a still camera over an empty floor.
  std::unique_ptr<ar::PoseSource> source;
  /// The recorded session's folder when `source` replays one: saved with the session, so that
  /// resuming can open it again.
  std::string source_folder;
  /// Loads GL entry points from the context current on the GL thread.
  render::Renderer::GetProcAddress get_proc = nullptr;
  /// The bundled assets, read-only: `models/` (the sample models), `fonts/` (the panel's font).
  std::string asset_dir;
  /// App-private and writable, kept across runs: the autosaved session and the committed model.
  std::string state_dir;
  /// Where exports and screenshots go (a phone app's documents; the desktop's working folder).
  std::string export_dir;
  /// Folders whose models the panel's file list offers besides the bundled ones.
  std::vector<std::string> model_dirs;
  /// Where the details go that the panel leaves out (rigging's notes and numbers, errors): the
  /// platform's log. Empty: standard error.
  std::function<void(const std::string& line)> log;
  /// Desktop only: controls of the platform's own (free camera, opening a recorded session),
  /// drawn at the end of the panel with Dear ImGui. Empty elsewhere.
  std::function<void()> extra_panel;
};

/// What the app starts with.
struct Options {
  std::string model;  // a model file; empty: the bundled sample
  int handles = 24;
  bool resume = false;  // restore the autosaved session in state_dir instead
};

/// The view's edges that system bars, notches or rounded corners cover, in view pixels.
struct SafeArea {
  float top = 0.0f;
  float right = 0.0f;
  float bottom = 0.0f;
  float left = 0.0f;
};

/// Per-frame input from the platform besides touches.
struct FrameInput {
  glm::ivec2 view_size{0};     // pixels of the framebuffer drawn into
  double time = 0.0;           // seconds, monotonic
  float pixels_per_mm = 4.0f;  // view density, for touch targets and the panel's size
  /// How far the camera image is turned, clockwise, to stand upright in the view: 0 or 180 in
  /// landscape and 90 or 270 in portrait on a phone whose camera is landscape.
  int display_rotation = 0;
  SafeArea safe_area;
  bool show_ui = true;  // draw the panel (and let it take touches)
  /// Desktop free camera: overrides the source's camera pose for this frame.
  std::optional<glm::mat4> camera_override;
  /// The GL_TEXTURE_EXTERNAL_OES texture the platform's camera writes (Android: the one given to
  /// ArSession_setCameraTextureName), drawn behind the model for the frames that say where it
  /// shows (ar::CameraFrame::texture_corners) when the renderer can sample it; 0: none.
  std::uint32_t camera_texture = 0;
};

}  // namespace posable::app
