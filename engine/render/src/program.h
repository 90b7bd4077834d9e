#pragma once
// A linked GLSL program owned by the pass that draws with it, with its uniform locations looked up
// once per name. Sources are GLSL ES 3.00 without a #version line (#extension lines at their top
// are kept right after it): the prologue, written here once for every shader, adds the version
// for the context (300 es or 330 core), default
// precisions and the mode constants of shader_modes.h. Private to posable::render; GL thread only.

#include <string>
#include <utility>
#include <vector>

#include "gl.h"

namespace posable::render::detail {

class Program {
 public:
  Program() = default;
  ~Program() { reset(); }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  /// Compiles `vert` and `frag` (each the concatenation of its chunks, named for messages) and
  /// links them, with `feedback` varyings captured interleaved when given. Returns the compile or
  /// link log as an error; on success the program is ready to use.
  std::string link(const Gl& gl, const std::string& vert, const char* vert_name,
                   const std::string& frag, const char* frag_name,
                   const std::vector<const char*>& feedback = {});

  [[nodiscard]] GLuint id() const { return id_; }

  /// The location of uniform `name` (a string literal: the pointer is kept), -1 when the program
  /// has none of that name.
  GLint operator[](const char* name);

  /// Deletes the program in the current context (nothing when the entry points are cleared).
  void reset();

 private:
  const Gl* gl_ = nullptr;
  GLuint id_ = 0;
  std::vector<std::pair<const char*, GLint>> uniforms_;
};

/// The prologue prepended to every shader of a context of this kind.
std::string shader_prologue(bool gles);

}  // namespace posable::render::detail
