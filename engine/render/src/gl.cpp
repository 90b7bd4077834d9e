#include "gl.h"

#include <cstring>

namespace posable::render::detail {

std::string Gl::load(void* (*get_proc)(const char*)) {
  if (get_proc == nullptr) return "no GL proc-address function given";
    // Function pointers are loaded as untyped addresses; the cast through a union-free memcpy keeps
    // -Wold-style-cast and -Wcast-function-type quiet and is well defined on every GL platform.
#define POSABLE_GL_LOAD(fn, type)                                         \
  {                                                                       \
    void* address = get_proc("gl" #fn);                                   \
    if (address == nullptr) return "GL entry point gl" #fn " is missing"; \
    std::memcpy(&(fn), &address, sizeof(fn));                             \
  }
  POSABLE_GL_FUNCTIONS(POSABLE_GL_LOAD)
#undef POSABLE_GL_LOAD
  const auto* version = reinterpret_cast<const char*>(GetString(GL_VERSION));
  if (version == nullptr) return "glGetString(GL_VERSION) failed: is a GL context current?";
  gles = std::strncmp(version, "OpenGL ES", 9) == 0;
  return {};
}

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "unknown GL error";
  }
}

std::string take_error(const Gl& gl, const std::string& where) {
  const GLenum first = gl.GetError();
  if (first == GL_NO_ERROR) return {};
  for (int i = 0; i < 32 && gl.GetError() != GL_NO_ERROR; ++i) {
  }
  return std::string(gl_error_name(first)) + " while " + where;
}

}  // namespace posable::render::detail
