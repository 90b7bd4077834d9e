#pragma once
// An OpenGL ES 3.0 context on the activity's window through EGL, current on the glue's thread.
// It lives with the window (the lifecycle makes it at APP_CMD_INIT_WINDOW and drops it at
// APP_CMD_TERM_WINDOW), and is remade when EGL reports it lost.
//
// Thread: the glue's thread only.

#include <EGL/egl.h>

#include <glm/glm.hpp>
#include <string>

struct ANativeWindow;

namespace posable::android {

class EglWindow {
 public:
  EglWindow() = default;
  ~EglWindow() { drop(); }
  EglWindow(const EglWindow&) = delete;
  EglWindow& operator=(const EglWindow&) = delete;

  /// A GLES 3.0 context (RGBA8, 24-bit depth) with a surface on `window`, made current. Returns
  /// false with a message the person can read.
  bool make(ANativeWindow* window, std::string& error);
  /// Destroys the surface and the context (the app has forgotten its objects).
  void drop();
  [[nodiscard]] bool live() const { return context_ != EGL_NO_CONTEXT; }

  enum class Swap { Shown, ContextLost, Failed };
  /// Shows the frame. ContextLost: EGL_CONTEXT_LOST, remake the context (the lifecycle's
  /// context_lost()).
  Swap swap();
  /// The surface's size in pixels (what the core draws into).
  [[nodiscard]] glm::ivec2 size() const;

  /// The GL loader the core is given: eglGetProcAddress, else the symbol libGLESv3 exports.
  static void* get_proc(const char* name);

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
};

}  // namespace posable::android
