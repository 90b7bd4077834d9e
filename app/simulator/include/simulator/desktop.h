#pragma once
// The desktop side of the simulator around the app core: it opens the camera the command line
// names (a recorded session, a marker board on a video or webcam, or none), hands the core the
// source tree's assets and the user's state folder, adds its own controls to the panel (the free
// camera, the bundled recorded sessions) and moves the free camera with the keyboard. The GLFW
// window and the headless loop both drive one of these, as a phone shell drives the core.
//
// Thread: the GL thread, like the app core.

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <app/app.h>
#include <simulator/config.h>

namespace posable::simulator {

/// Keyboard motion of the free camera, each -1..1: x right, y up, z backwards (camera axes);
/// turn is yaw (left positive) and pitch (up positive).
struct DeviceMotion {
  glm::vec3 move{0.0f};
  glm::vec2 turn{0.0f};
};

/// What a phone of the simulated kind reports: density and safe areas (a 6.1-inch phone, 1170 x
/// 2532 pixels). A view of another size is that phone scaled to the view's short side.
app::FrameInput phone_input(glm::ivec2 view_size);

class Desktop {
 public:
  /// Opens the source, then the app core on the current GL context. Returns null and sets
  /// `error` (naming the file and the problem) when either cannot be opened.
  static std::unique_ptr<Desktop> create(const Config& config,
                                         render::Renderer::GetProcAddress get_proc,
                                         std::string& error);

  [[nodiscard]] app::App& app() { return *app_; }

  /// One frame of the app with the free camera applied.
  void frame(app::FrameInput input, const DeviceMotion& motion);

  /// Replays a recorded session folder from now on. Returns "" or the problem.
  std::string open_session(const std::string& folder);

  void set_free_camera(bool on);
  [[nodiscard]] bool free_camera() const { return free_camera_; }

 private:
  Desktop() = default;
  void extra_panel();

  Config config_;
  std::unique_ptr<app::App> app_;
  bool free_camera_ = false;
  bool have_free_pose_ = false;
  glm::mat4 free_pose_{1.0f};
  double last_time_ = -1.0;
  std::vector<std::string> sessions_;  // bundled recorded sessions, for the panel
};

/// The headless simulator: an offscreen EGL context, the same Desktop and frame loop, the
/// gesture script, frames written to config.out as frame_NNNN.png and a per-frame report
/// frames.json. Returns the process exit code (0 on success) and prints errors to stderr.
int run_headless(const Config& config);

}  // namespace posable::simulator
