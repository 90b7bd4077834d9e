#include "glfw_loop.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <simulator/desktop.h>

namespace posable::platform {
namespace {

void* get_proc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

void on_glfw_error(int code, const char* text) {
  std::fprintf(stderr, "posable: GLFW error %d: %s\n", code, text);
}

// The second finger of a twist sits this far (view pixels) left of where the button went down,
// the first follows the mouse from the same distance right of it, so turning the mouse around
// the press point turns the line between the fingers.
constexpr float twist_arm = 60.0f;

struct Mouse {
  bool one = false;  // one finger down
  bool two = false;  // two fingers down
  glm::vec2 anchor{0.0f};
};

// Files dropped on the window: a recorded session folder (or its session.json) replays; anything
// else opens as a model.
struct Drops {
  std::vector<std::string> paths;
};

void on_drop(GLFWwindow* window, int count, const char** paths) {
  auto* drops = static_cast<Drops*>(glfwGetWindowUserPointer(window));
  for (int i = 0; i < count; ++i) drops->paths.emplace_back(paths[i]);
}

void open_dropped(simulator::Desktop& desktop, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path folder = fs::path(path);
  if (folder.filename() == "session.json") folder = folder.parent_path();
  if (fs::is_regular_file(folder / "session.json", ec)) {
    const std::string error = desktop.open_session(folder.string());
    desktop.app().show_message(error.empty() ? "replaying " + folder.string() : error);
    return;
  }
  (void)desktop.app().command(app::command::OpenModel{path});
}

float pixels_per_mm(GLFWwindow* window) {
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  int mm_w = 0, mm_h = 0;
  if (monitor != nullptr) glfwGetMonitorPhysicalSize(monitor, &mm_w, &mm_h);
  const GLFWvidmode* mode = monitor != nullptr ? glfwGetVideoMode(monitor) : nullptr;
  int win_w = 0, win_h = 0, fb_w = 0, fb_h = 0;
  glfwGetWindowSize(window, &win_w, &win_h);
  glfwGetFramebufferSize(window, &fb_w, &fb_h);
  const float fb_scale = win_w > 0 ? static_cast<float>(fb_w) / static_cast<float>(win_w) : 1.0f;
  if (mode != nullptr && mm_w > 0) {
    return fb_scale * static_cast<float>(mode->width) / static_cast<float>(mm_w);
  }
  return fb_scale * 96.0f / 25.4f;
}

}  // namespace

int run_desktop(const simulator::Config& config) {
  glfwSetErrorCallback(on_glfw_error);
  if (glfwInit() == GLFW_FALSE) {
    std::fprintf(stderr,
                 "posable: no display to open a window on; run under xvfb-run -a, or use "
                 "--headless --frames N --out DIR\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(config.size.x, config.size.y, "Posable", nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "posable: cannot open a window with an OpenGL 3.3 core context\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(config.frames > 0 ? 0 : 1);
  Drops drops;
  glfwSetWindowUserPointer(window, &drops);
  glfwSetDropCallback(window, on_drop);

  int status = 0;
  {
    std::string error;
    std::unique_ptr<simulator::Desktop> desktop =
        simulator::Desktop::create(config, &get_proc, error);
    if (!desktop) {
      std::fprintf(stderr, "posable: %s\n", error.c_str());
      status = 1;
    }
    app::App* app = desktop ? &desktop->app() : nullptr;
    Mouse mouse;
    for (int frame = 0; app != nullptr && glfwWindowShouldClose(window) == GLFW_FALSE; ++frame) {
      glfwPollEvents();
      int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
      glfwGetFramebufferSize(window, &fb_w, &fb_h);
      glfwGetWindowSize(window, &win_w, &win_h);
      if (fb_w <= 0 || fb_h <= 0) continue;  // minimized
      const float scale = win_w > 0 ? static_cast<float>(fb_w) / static_cast<float>(win_w) : 1.0f;
      const double now = glfwGetTime();
      for (const std::string& path : drops.paths) open_dropped(*desktop, path);
      drops.paths.clear();

      // The mouse as touches: left is one finger; right, or left with Ctrl, two (the twist).
      double cx = 0.0, cy = 0.0;
      glfwGetCursorPos(window, &cx, &cy);
      const glm::vec2 at(static_cast<float>(cx) * scale, static_cast<float>(cy) * scale);
      const bool ctrl = glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                        glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
      const bool left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
      const bool right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
      const bool want_two = right || (left && ctrl);
      const bool want_one = left && !want_two;
      const glm::vec2 arm(twist_arm * scale, 0.0f);
      using posing::TouchPhase;
      if (mouse.one && !want_one) {
        app->touch({1, TouchPhase::Ended, at, now});
        mouse.one = false;
      }
      if (mouse.two && !want_two) {
        app->touch({3, TouchPhase::Ended, at + arm, now});
        app->touch({2, TouchPhase::Ended, mouse.anchor - arm, now});
        mouse.two = false;
      }
      if (want_one && !mouse.one && !mouse.two) {
        app->touch({1, TouchPhase::Began, at, now});
        mouse.one = true;
      } else if (mouse.one) {
        app->touch({1, TouchPhase::Moved, at, now});
      }
      if (want_two && !mouse.two && !mouse.one) {
        mouse.anchor = at;
        app->touch({2, TouchPhase::Began, at - arm, now});
        app->touch({3, TouchPhase::Began, at + arm, now});
        mouse.two = true;
      } else if (mouse.two) {
        app->touch({3, TouchPhase::Moved, at + arm, now});
      }

      // The keyboard moves the device in free-camera mode.
      app::FrameInput input =
          config.phone ? simulator::phone_input({fb_w, fb_h}) : app::FrameInput{};
      input.view_size = {fb_w, fb_h};
      input.time = now;
      if (!config.phone) input.pixels_per_mm = pixels_per_mm(window);
      auto key = [&](int k) { return glfwGetKey(window, k) == GLFW_PRESS ? 1.0f : 0.0f; };
      simulator::DeviceMotion motion;
      motion.move = {key(GLFW_KEY_D) - key(GLFW_KEY_A), key(GLFW_KEY_E) - key(GLFW_KEY_Q),
                     key(GLFW_KEY_S) - key(GLFW_KEY_W)};
      motion.turn = {key(GLFW_KEY_LEFT) - key(GLFW_KEY_RIGHT),
                     key(GLFW_KEY_UP) - key(GLFW_KEY_DOWN)};
      if (glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS) {
        glfwSetWindowShouldClose(window, GLFW_TRUE);
      }
      const bool last = config.frames > 0 && frame + 1 >= config.frames;
      if (last && !config.screenshot.empty()) {
        (void)app->command(app::command::Screenshot{config.screenshot, true});
      }
      desktop->frame(input, motion);
      glfwSwapBuffers(window);
      if (last) break;
    }
    if (app != nullptr) {
      app->shutdown();
      if (!config.screenshot.empty() && app->message() != "saved " + config.screenshot) {
        std::fprintf(stderr, "posable: %s\n", app->message().c_str());
        status = 1;
      }
    }
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace posable::platform
