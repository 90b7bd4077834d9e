#include "glfw_loop.h"

#include <cstdio>
#include <memory>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <simulator/app.h>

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
  bool one = false;    // one finger down
  bool two = false;    // two fingers down
  glm::vec2 anchor{0.0f};
};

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
  GLFWwindow* window =
      glfwCreateWindow(config.size.x, config.size.y, "Posable", nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "posable: cannot open a window with an OpenGL 3.3 core context\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(config.frames > 0 ? 0 : 1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the session file is the only thing the app saves
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int status = 0;
  {
    std::string error;
    std::unique_ptr<simulator::App> app = simulator::App::create(config, &get_proc, error);
    if (!app) {
      std::fprintf(stderr, "posable: %s\n", error.c_str());
      status = 1;
    }
    Mouse mouse;
    for (int frame = 0; app && glfwWindowShouldClose(window) == GLFW_FALSE; ++frame) {
      glfwPollEvents();
      int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
      glfwGetFramebufferSize(window, &fb_w, &fb_h);
      glfwGetWindowSize(window, &win_w, &win_h);
      if (fb_w <= 0 || fb_h <= 0) continue;  // minimized
      const float scale = win_w > 0 ? static_cast<float>(fb_w) / static_cast<float>(win_w) : 1.0f;
      const double now = glfwGetTime();

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      const ImGuiIO& io = ImGui::GetIO();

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
      const bool free = !io.WantCaptureMouse;
      if (want_one && !mouse.one && !mouse.two && free) {
        app->touch({1, TouchPhase::Began, at, now});
        mouse.one = true;
      } else if (mouse.one) {
        app->touch({1, TouchPhase::Moved, at, now});
      }
      if (want_two && !mouse.two && !mouse.one && free) {
        mouse.anchor = at;
        app->touch({2, TouchPhase::Began, at - arm, now});
        app->touch({3, TouchPhase::Began, at + arm, now});
        mouse.two = true;
      } else if (mouse.two) {
        app->touch({3, TouchPhase::Moved, at + arm, now});
      }

      // The keyboard moves the device in free-camera mode.
      simulator::FrameInput input;
      input.view_size = {fb_w, fb_h};
      input.time = now;
      input.pixels_per_mm = pixels_per_mm(window);
      input.panel = true;
      if (!io.WantCaptureKeyboard) {
        auto key = [&](int k) { return glfwGetKey(window, k) == GLFW_PRESS ? 1.0f : 0.0f; };
        input.move = {key(GLFW_KEY_D) - key(GLFW_KEY_A), key(GLFW_KEY_E) - key(GLFW_KEY_Q),
                      key(GLFW_KEY_S) - key(GLFW_KEY_W)};
        input.turn = {key(GLFW_KEY_LEFT) - key(GLFW_KEY_RIGHT),
                      key(GLFW_KEY_UP) - key(GLFW_KEY_DOWN)};
        if (glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS) {
          glfwSetWindowShouldClose(window, GLFW_TRUE);
        }
      }
      const bool last = config.frames > 0 && frame + 1 >= config.frames;
      if (last && !config.screenshot.empty()) app->request_screenshot(config.screenshot);
      app->frame(input);
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      glfwSwapBuffers(window);
      if (last) {
        if (!app->screenshot_error().empty()) {
          std::fprintf(stderr, "posable: %s\n", app->screenshot_error().c_str());
          status = 1;
        }
        break;
      }
    }
    if (app) app->shutdown();
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace posable::platform
