#pragma once
// The app's entry points. The platform layer owns the window, the GL context and the main loop
// (on phones the OS owns the loop), and only forwards to these: create once with a current GL
// context, then per display frame queue touches and call frame(), and finally shutdown().
//
// Thread: every member is called on the GL thread with the context given to create() current.
// frame() never blocks on rigging (that runs on the editing session's worker) and reads at most
// one camera frame from the source.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <ar/frame.h>
#include <editor/editing_session.h>
#include <posing/touch.h>
#include <render/renderer.h>
#include <simulator/config.h>

namespace posable::ar {
class PoseSource;
}

namespace posable::simulator {

/// Per-frame input from the platform besides touches.
struct FrameInput {
  glm::ivec2 view_size{0};       // pixels of the framebuffer drawn into
  double time = 0.0;             // seconds, monotonic
  float pixels_per_mm = 4.0f;    // view density, for touch targets
  /// Free-camera motion, each -1..1: x right, y up, z backwards (camera axes); turn is yaw
  /// (left positive) and pitch (up positive).
  glm::vec3 move{0.0f};
  glm::vec2 turn{0.0f};
  bool panel = false;            // an ImGui frame is open: build the panel into it
};

/// What the last frame showed, for the status line, the headless report and tests.
struct FrameReport {
  std::int64_t source_frame = -1;
  double replay_seconds = 0.0;
  std::string tracking;          // "normal", "limited (initializing)", ...
  int selected = -1;
  glm::vec2 selected_pixel{0.0f};  // view pixels of the selected handle
  float selected_depth = 0.0f;
  std::vector<glm::vec2> handle_pixels;  // every handle, view pixels
  std::uint64_t pose_version = 0;
  bool rigged = false;
  double draw_ms = 0.0;          // CPU time of the frame's work (GPU time excluded)
};

class App {
 public:
  /// Opens the model and the camera source the config names, and creates the renderer on the
  /// current GL context. Returns null and sets `error` (naming the file and the problem) when the
  /// renderer, the model or the source cannot be opened.
  static std::unique_ptr<App> create(const Config& config,
                                     render::Renderer::GetProcAddress get_proc,
                                     std::string& error);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  /// Queues a touch; it is applied in the next frame() with that frame's camera.
  void touch(const posing::TouchEvent& event);

  /// Runs one frame: next camera frame, rig results, queued touches, posing, drawing into the
  /// bound framebuffer, and the panel when input.panel is set.
  void frame(const FrameInput& input);

  /// Saves the session. Call once before destroying the app.
  void shutdown();

  /// Runs one script command (simulator/script.h) before the next frame. Returns "" or why not.
  std::string command(const std::string& verb, const std::string& text, double number,
                      bool flag, glm::vec2 position);

  /// Writes what the next frame draws to `path` as PNG.
  void request_screenshot(const std::string& path) { screenshot_path_ = path; }
  /// The last screenshot's result ("" when it worked or none was taken).
  [[nodiscard]] const std::string& screenshot_error() const { return screenshot_error_; }

  [[nodiscard]] const FrameReport& report() const { return report_; }
  [[nodiscard]] editor::EditingSession& session() { return session_; }
  [[nodiscard]] render::Renderer& renderer() { return *renderer_; }
  /// The latest message for the person (errors of open, export, screenshot, posing status).
  [[nodiscard]] const std::string& message() const { return message_; }
  /// Pauses or plays the replay; headless runs step one camera frame per app frame.
  void set_stepping(bool stepping);

 private:
  App() = default;
  std::string open_source(const std::string& session_dir);
  void synthetic_frame(glm::ivec2 view_size);
  camera::Camera camera(const FrameInput& input) const;
  void upload_if_changed();
  void apply_touches(const posing::GestureView& view, const camera::DisplayTransform& display);
  void update_free_camera(const FrameInput& input, double dt);
  void build_panel();
  void fill_report(const posing::GestureView& view);

  Config config_;
  std::unique_ptr<render::Renderer> renderer_;
  editor::EditingSession session_;
  std::unique_ptr<ar::PoseSource> source_;
  std::string source_dir_;
  ar::CameraFrame frame_;
  bool have_frame_ = false;
  bool stepping_ = false;
  bool paused_ = false;
  bool placed_ = false;
  bool ever_tracked_ = false;
  glm::mat4 last_pose_{1.0f};
  bool step_once_ = false;

  std::vector<posing::TouchEvent> touches_;
  std::uint64_t uploaded_model_ = 0;
  std::uint64_t uploaded_pose_ = ~std::uint64_t{0};
  bool place_tool_ = false;
  bool free_camera_ = false;
  glm::mat4 free_pose_{1.0f};
  double last_time_ = -1.0;
  render::ShadeMode shade_ = render::ShadeMode::Lit;
  bool draw_handles_ = true;

  std::string screenshot_path_;
  std::string screenshot_error_;
  std::string message_;
  FrameReport report_;

  // Panel text fields.
  char model_field_[512] = {};
  char session_field_[512] = {};
  char export_field_[512] = "posed.glb";
  char screenshot_field_[512] = "screenshot.png";
  bool export_baked_ = false;
  int handle_slider_ = 24;
};

/// The headless simulator: an offscreen EGL context, the same App and frame loop, the gesture
/// script, frames written to config.out as frame_NNNN.png and a per-frame report frames.json.
/// Returns the process exit code (0 on success) and prints errors to stderr.
int run_headless(const Config& config);

}  // namespace posable::simulator
