#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <render/offscreen.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace posable::render {

struct OffscreenContext::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
};

namespace {

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

std::string egl_error(const char* step) {
  char code[16];
  std::snprintf(code, sizeof(code), "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string("EGL: ") + step + " failed (error " + code + ")";
}

// Surfaceless (Mesa) needs no X server; the default display works under Xvfb and on drivers
// without the surfaceless platform.
EGLDisplay open_display() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display != nullptr) {
      EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, nullptr, nullptr);
      if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr) == EGL_TRUE) return d;
    }
  }
  EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr) == EGL_TRUE) return d;
  return EGL_NO_DISPLAY;
}

}  // namespace

std::unique_ptr<OffscreenContext> OffscreenContext::create(ContextApi api, std::string& error) {
  std::unique_ptr<OffscreenContext> ctx(new OffscreenContext());
  ctx->api_ = api;
  ctx->egl_ = std::make_unique<Egl>();
  Egl& e = *ctx->egl_;
  e.display = open_display();
  if (e.display == EGL_NO_DISPLAY) {
    error = egl_error("opening a display (surfaceless or default)");
    return nullptr;
  }
  const bool gles = api == ContextApi::Gles3;
  if (eglBindAPI(gles ? EGL_OPENGL_ES_API : EGL_OPENGL_API) != EGL_TRUE) {
    error = egl_error(gles ? "eglBindAPI(GLES)" : "eglBindAPI(OpenGL)");
    return nullptr;
  }
  const bool surfaceless =
      has_extension(eglQueryString(e.display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context");
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                   surfaceless ? 0 : EGL_PBUFFER_BIT,
                                   EGL_RENDERABLE_TYPE,
                                   gles ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT,
                                   EGL_RED_SIZE,
                                   8,
                                   EGL_GREEN_SIZE,
                                   8,
                                   EGL_BLUE_SIZE,
                                   8,
                                   EGL_ALPHA_SIZE,
                                   8,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(e.display, config_attribs, &config, 1, &count) != EGL_TRUE || count < 1) {
    error = egl_error(gles ? "choosing a GLES 3 config" : "choosing a desktop GL config");
    return nullptr;
  }
  std::vector<EGLint> context_attribs = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION,
                                         gles ? 0 : 3};
  if (!gles) {
    context_attribs.insert(context_attribs.end(),
                           {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT});
  }
  context_attribs.push_back(EGL_NONE);
  e.context = eglCreateContext(e.display, config, EGL_NO_CONTEXT, context_attribs.data());
  if (e.context == EGL_NO_CONTEXT) {
    error = egl_error(gles ? "creating a GLES 3.0 context" : "creating a GL 3.3 core context");
    return nullptr;
  }
  if (!surfaceless) {
    const EGLint pbuffer_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    e.surface = eglCreatePbufferSurface(e.display, config, pbuffer_attribs);
    if (e.surface == EGL_NO_SURFACE) {
      error = egl_error("creating a 1x1 pbuffer");
      return nullptr;
    }
  }
  if (!ctx->make_current()) {
    error = egl_error("eglMakeCurrent");
    return nullptr;
  }
  return ctx;
}

OffscreenContext::~OffscreenContext() {
  if (!egl_ || egl_->display == EGL_NO_DISPLAY) return;
  eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (egl_->surface != EGL_NO_SURFACE) eglDestroySurface(egl_->display, egl_->surface);
  if (egl_->context != EGL_NO_CONTEXT) eglDestroyContext(egl_->display, egl_->context);
  // The display is shared by every context in the process; eglTerminate would pull it from under
  // the others, so it is left initialised (EGL reference-counts nothing here).
}

bool OffscreenContext::make_current() {
  if (!egl_) return false;
  eglBindAPI(api_ == ContextApi::Gles3 ? EGL_OPENGL_ES_API : EGL_OPENGL_API);
  return eglMakeCurrent(egl_->display, egl_->surface, egl_->surface, egl_->context) == EGL_TRUE;
}

void* OffscreenContext::get_proc_address(const char* name) {
  auto address = eglGetProcAddress(name);
  void* out = nullptr;
  static_assert(sizeof(out) == sizeof(address));
  std::memcpy(&out, &address, sizeof(out));
  return out;
}

}  // namespace posable::render
