#include "egl_window.h"

#include <EGL/eglext.h>
#include <android/native_window.h>
#include <dlfcn.h>

#include <cstdio>

namespace posable::android {
namespace {

std::string egl_error(const char* step) {
  char code[16];
  std::snprintf(code, sizeof(code), "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string("OpenGL ES 3.0 is not available (") + step + ", EGL error " + code + ")";
}

}  // namespace

bool EglWindow::make(ANativeWindow* window, std::string& error) {
  drop();
  display_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (display_ == EGL_NO_DISPLAY || eglInitialize(display_, nullptr, nullptr) != EGL_TRUE) {
    error = egl_error("eglInitialize");
    display_ = EGL_NO_DISPLAY;
    return false;
  }
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_ES3_BIT_KHR,
                                   EGL_SURFACE_TYPE,
                                   EGL_WINDOW_BIT,
                                   EGL_RED_SIZE,
                                   8,
                                   EGL_GREEN_SIZE,
                                   8,
                                   EGL_BLUE_SIZE,
                                   8,
                                   EGL_ALPHA_SIZE,
                                   8,
                                   EGL_DEPTH_SIZE,
                                   24,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(display_, config_attribs, &config, 1, &count) != EGL_TRUE || count < 1) {
    error = egl_error("eglChooseConfig");
    drop();
    return false;
  }
  // The window's buffers in the config's format, at the window's own size.
  EGLint format = 0;
  eglGetConfigAttrib(display_, config, EGL_NATIVE_VISUAL_ID, &format);
  ANativeWindow_setBuffersGeometry(window, 0, 0, format);

  const EGLint context_attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 3, EGL_NONE};
  context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
  if (context_ == EGL_NO_CONTEXT) {
    error = egl_error("eglCreateContext");
    drop();
    return false;
  }
  surface_ = eglCreateWindowSurface(display_, config, window, nullptr);
  if (surface_ == EGL_NO_SURFACE) {
    error = egl_error("eglCreateWindowSurface");
    drop();
    return false;
  }
  if (eglMakeCurrent(display_, surface_, surface_, context_) != EGL_TRUE) {
    error = egl_error("eglMakeCurrent");
    drop();
    return false;
  }
  eglSwapInterval(display_, 1);
  return true;
}

void EglWindow::drop() {
  if (display_ == EGL_NO_DISPLAY) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
  eglTerminate(display_);
  display_ = EGL_NO_DISPLAY;
  context_ = EGL_NO_CONTEXT;
  surface_ = EGL_NO_SURFACE;
}

EglWindow::Swap EglWindow::swap() {
  if (eglSwapBuffers(display_, surface_) == EGL_TRUE) return Swap::Shown;
  return eglGetError() == EGL_CONTEXT_LOST ? Swap::ContextLost : Swap::Failed;
}

glm::ivec2 EglWindow::size() const {
  EGLint w = 0, h = 0;
  if (surface_ != EGL_NO_SURFACE) {
    eglQuerySurface(display_, surface_, EGL_WIDTH, &w);
    eglQuerySurface(display_, surface_, EGL_HEIGHT, &h);
  }
  return {w, h};
}

void* EglWindow::get_proc(const char* name) {
  if (auto* p = reinterpret_cast<void*>(eglGetProcAddress(name))) return p;
  return dlsym(RTLD_DEFAULT, name);
}

}  // namespace posable::android
