#pragma once
// The last pass of a frame: the app's user interface (render/ui_drawing.h) over everything else.
// Private to posable::render; GL thread only, like the renderer that owns it.

#include <cstdint>
#include <string>
#include <vector>

#include <render/ui_drawing.h>

#include "gl.h"

namespace posable::render::detail {

class UiPass {
 public:
  /// Takes the linked ui.vert + ui.frag program (owned by the caller) and creates the buffers.
  void init(const Gl& gl, GLuint program);
  /// Deletes the buffers and every texture made here, in the current context.
  void release();
  /// Forgets them without a GL call (their context is gone).
  void abandon() {
    gl_ = nullptr;
    textures_.clear();
  }

  /// An RGBA8 texture (row 0 at the top, tightly packed) for UiCommand::texture; 0 and `error`
  /// set when the size is impossible.
  std::uint32_t create_texture(const std::uint8_t* rgba, int width, int height,
                               int max_texture_size, std::string& error);

  /// Draws `drawing` into the bound framebuffer of `view_size` pixels and leaves blending,
  /// scissor and depth test off. Returns the number of draw calls.
  int draw(const UiDrawing& drawing, glm::ivec2 view_size);

 private:
  const Gl* gl_ = nullptr;
  GLuint program_ = 0;
  GLint view_size_location_ = -1;
  GLint texture_location_ = -1;
  GLuint vao_ = 0;
  GLuint vbo_ = 0;
  GLuint ibo_ = 0;
  std::vector<GLuint> textures_;
};

}  // namespace posable::render::detail
