#pragma once
// A headless GL context through EGL (surfaceless where the driver offers it, else a 1x1
// pbuffer), for tests, benchmarks and command-line rendering. On phones and in the desktop
// simulator the platform layer owns the context instead and hands the renderer its own
// proc-address function.
//
// Threads: a context is current on the thread that created it; create, use and destroy it on one
// thread (the GL thread).

#include <memory>
#include <string>

namespace posable::render {

enum class ContextApi {
  Gles3,     // OpenGL ES 3.0 (what phones run)
  Desktop33  // desktop OpenGL 3.3 core profile
};

/// An EGL display + context made current on the calling thread.
class OffscreenContext {
 public:
  /// Creates a context of `api` and makes it current. Returns null and sets `error` to a message
  /// that says which EGL step failed (no display, no config, no context) when it cannot.
  static std::unique_ptr<OffscreenContext> create(ContextApi api, std::string& error);

  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this context current on the calling thread again (after another was made current).
  bool make_current();

  /// The proc-address function to hand to Renderer::create (eglGetProcAddress).
  static void* get_proc_address(const char* name);

  [[nodiscard]] ContextApi api() const { return api_; }

 private:
  OffscreenContext() = default;
  struct Egl;
  std::unique_ptr<Egl> egl_;
  ContextApi api_ = ContextApi::Gles3;
};

}  // namespace posable::render
