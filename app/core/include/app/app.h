#pragma once
// The app core that every platform drives. The OS owns the main loop on a phone, so the core
// offers entry points and the platform only forwards to them:
//
//   create(host, options)       once, on the GL thread with a context current
//   touch(event)                for every finger event (view pixels, origin top left)
//   command(c)                  for a button of a phone's own UI or a script line
//   frame(input)                once per display frame: camera, rig results, touches, drawing
//   pause() / resume()          when the app leaves and comes back to the foreground
//   surface_lost() /            when the GL context goes away and when a new one is current
//   surface_created(get_proc)
//   shutdown()                  before the app goes
//
// The core draws the camera image, the model, its handles and its own panel (Dear ImGui, drawn
// by the renderer and fed the same touches; a touch that lands on the panel is the panel's).
// It never opens a camera or a file dialog itself: the platform hands it the pose source and
// the folders (app/host.h).
//
// Thread: every member is called on the GL thread. frame() never waits for rigging or for a
// file: rigging runs on the editing session's worker, file work on its I/O thread.

#include <app/command.h>
#include <app/host.h>
#include <ar/frame.h>
#include <editor/editing_session.h>
#include <posing/placement_gesture.h>
#include <posing/touch.h>
#include <render/renderer.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace posable::app {

class Ui;

/// The smallest side of anything a finger is meant to hit in the panel.
inline constexpr float touch_target_mm = 9.0f;

/// An interactive control of the panel as last drawn: its label and where it is (x0, y0, x1, y1,
/// view pixels).
struct UiControl {
  std::string label;
  glm::vec4 rect{0.0f};
};

/// What the last frame showed, for the status line, the headless report and tests.
struct FrameReport {
  std::int64_t source_frame = -1;
  double replay_seconds = 0.0;
  std::string tracking;  // "normal", "limited (initializing)", ...
  int selected = -1;
  glm::vec2 selected_pixel{0.0f};  // view pixels of the selected handle
  float selected_depth = 0.0f;
  std::vector<glm::vec2> handle_pixels;  // every handle, view pixels
  /// Where the model's rest bounding box falls in the view (x0, y0, x1, y1 pixels); `model_shown`
  /// is false before it is drawn.
  glm::vec4 model_rect{0.0f};
  bool model_shown = false;
  std::uint64_t pose_version = 0;
  bool rigged = false;
  double draw_ms = 0.0;  // CPU time of the frame's work (GPU time excluded)
  /// The panel's interactive controls this frame, for layout checks and tests.
  std::vector<UiControl> ui_controls;
  /// The panel's windows this frame; touches that begin inside them go to the panel.
  std::vector<glm::vec4> ui_windows;
};

class App {
 public:
  /// Creates the renderer on the current GL context and starts opening the model (or the saved
  /// session) on the I/O thread. Returns null and sets `error` when the renderer cannot be made
  /// or the host is unusable (no GL loader, no state folder).
  static std::unique_ptr<App> create(Host host, const Options& options, std::string& error);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  /// Queues a touch; it is applied in the next frame() with that frame's camera.
  void touch(const posing::TouchEvent& event);

  /// Carries out a command before the next frame is drawn. Returns "" or why it cannot be done
  /// now (also shown in the panel); work that goes on in the background reports through
  /// message().
  std::string command(const Command& command);

  /// Runs one frame: next camera frame, rig and file results, queued touches, posing, drawing
  /// into the bound framebuffer (the panel last, when input.show_ui).
  void frame(const FrameInput& input);

  /// The app goes to the background: the session is saved (this waits for it: the OS may end
  /// the process next) and the source is paused.
  void pause();
  void resume();

  /// The GL context is gone (its objects with it): forget them without touching GL.
  void surface_lost();
  /// A new GL context is current: make the renderer again and upload what is shown. Returns ""
  /// or the problem.
  std::string surface_created(render::Renderer::GetProcAddress get_proc);

  /// Saves the session and waits for the I/O thread. Call once before destroying the app.
  void shutdown();

  /// Replaces the camera (the simulator opening another recorded session; `folder` as
  /// Host::source_folder). Null: a still camera.
  void set_source(std::unique_ptr<ar::PoseSource> source, std::string folder = {});
  [[nodiscard]] ar::PoseSource* source() { return host_.source.get(); }

  [[nodiscard]] const FrameReport& report() const { return report_; }
  [[nodiscard]] editor::EditingSession& session() { return session_; }
  /// Null between surface_lost() and surface_created().
  [[nodiscard]] render::Renderer* renderer() { return renderer_.get(); }
  /// The latest message for the person (results of open, export, screenshot; posing status).
  [[nodiscard]] const std::string& message() const { return message_; }
  /// Shows a message of the platform's own in the panel.
  void show_message(std::string message) { message_ = std::move(message); }
  /// The autosave file in the host's state folder.
  [[nodiscard]] std::string state_file() const;
  /// Headless runs step one camera frame per app frame instead of following the wall clock.
  void set_stepping(bool stepping);

 private:
  App();
  void next_camera_frame();
  void synthetic_frame(glm::ivec2 view_size);
  [[nodiscard]] camera::Camera camera(const FrameInput& input) const;
  void upload_if_changed();
  void log(const std::string& line) const;
  void route_touches(const posing::GestureView& view, bool ui_shown);
  void place_touch(const posing::TouchEvent& event, const posing::GestureView& view);
  void fill_report(const posing::GestureView& view);
  void build_panel(const FrameInput& input);
  void build_file_page();
  void screenshot(const render::FrameParams& params, const std::string& path);
  [[nodiscard]] std::string new_export_path(const char* suffix, const char* extension);

  Host host_;
  std::unique_ptr<render::Renderer> renderer_;
  editor::EditingSession session_;
  std::unique_ptr<Ui> ui_;
  ar::CameraFrame frame_;
  bool have_frame_ = false;
  bool stepping_ = false;
  bool paused_ = false;
  bool step_once_ = false;
  bool placed_ = false;
  bool ever_tracked_ = false;
  glm::mat4 last_pose_{1.0f};
  glm::ivec2 view_size_{0};
  int display_rotation_ = 0;

  std::uint64_t seen_opened_ = 0;  // session_.opened() when the model was last placed

  std::vector<posing::TouchEvent> touches_;
  std::int64_t ui_touch_ = -1;  // the finger the panel owns, from its Began to its end
  std::uint64_t uploaded_model_ = 0;
  std::uint64_t uploaded_pose_ = ~std::uint64_t{0};
  bool placement_tool_ = false;
  posing::PlacementGesture placing_;
  editor::Placement gesture_start_;          // the placement before the placing gesture
  editor::Placement stretch_start_;          // ... and since its finger count last changed
  std::optional<glm::vec3> stretch_anchor_;  // the ground under the first finger then
  double last_time_ = -1.0;
  render::ShadeMode shade_ = render::ShadeMode::Lit;
  bool draw_handles_ = true;

  // Panel state.
  bool panel_open_ = true;
  bool file_page_ = false;
  bool files_listed_ = false;
  std::vector<std::string> model_files_;
  int handle_slider_ = 24;

  std::set<std::string> handed_out_;  // export paths given, whether or not written yet
  std::string screenshot_path_;
  bool screenshot_ui_ = true;
  std::string message_;
  FrameReport report_;
};

}  // namespace posable::app
