#include "program.h"

#include <cstring>

#include "shader_modes.h"

namespace posable::render::detail {

std::string shader_prologue(bool gles) {
  const std::string version = gles ? "#version 300 es\nprecision highp float;\n"
                                     "precision highp int;\nprecision highp sampler2D;\n"
                                   : "#version 330 core\n";
  return version + shader_mode_constants();
}

namespace {

std::string compile(const Gl& gl, GLenum stage, const std::string& source, const char* name,
                    GLuint& out) {
  // #extension lines at the top of a source go right after the version, before any statement.
  std::size_t body = 0;
  while (source.compare(body, 10, "#extension") == 0) {
    const std::size_t end = source.find('\n', body);
    body = end == std::string::npos ? source.size() : end + 1;
  }
  std::string text = shader_prologue(gl.gles);
  text.insert(text.find('\n') + 1, source, 0, body);
  text.append(source, body);
  const char* ptr = text.c_str();
  out = gl.CreateShader(stage);
  gl.ShaderSource(out, 1, &ptr, nullptr);
  gl.CompileShader(out);
  GLint ok = 0;
  gl.GetShaderiv(out, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return {};
  char log[2048] = {};
  gl.GetShaderInfoLog(out, sizeof(log), nullptr, log);
  gl.DeleteShader(out);
  out = 0;
  return std::string("shader ") + name + " does not compile: " + log;
}

}  // namespace

std::string Program::link(const Gl& gl, const std::string& vert, const char* vert_name,
                          const std::string& frag, const char* frag_name,
                          const std::vector<const char*>& feedback) {
  reset();
  GLuint vs = 0;
  GLuint fs = 0;
  if (std::string e = compile(gl, GL_VERTEX_SHADER, vert, vert_name, vs); !e.empty()) return e;
  if (std::string e = compile(gl, GL_FRAGMENT_SHADER, frag, frag_name, fs); !e.empty()) {
    gl.DeleteShader(vs);
    return e;
  }
  gl_ = &gl;
  id_ = gl.CreateProgram();
  gl.AttachShader(id_, vs);
  gl.AttachShader(id_, fs);
  if (!feedback.empty()) {
    gl.TransformFeedbackVaryings(id_, static_cast<GLsizei>(feedback.size()), feedback.data(),
                                 GL_INTERLEAVED_ATTRIBS);
  }
  gl.LinkProgram(id_);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return {};
  char log[2048] = {};
  gl.GetProgramInfoLog(id_, sizeof(log), nullptr, log);
  return std::string("program ") + vert_name + " + " + frag_name + " does not link: " + log;
}

GLint Program::operator[](const char* name) {
  for (const auto& [key, location] : uniforms_) {
    if (key == name || std::strcmp(key, name) == 0) return location;
  }
  const GLint location = gl_->GetUniformLocation(id_, name);
  uniforms_.emplace_back(name, location);
  return location;
}

void Program::reset() {
  if (id_ != 0 && gl_ != nullptr && gl_->DeleteProgram != nullptr) gl_->DeleteProgram(id_);
  gl_ = nullptr;
  id_ = 0;
  uniforms_.clear();
}

}  // namespace posable::render::detail
