#pragma once
// The last pass of a frame: the app's user interface (render/ui_drawing.h) over everything else,
// as indexed 2D triangle lists in view pixels, each command with its own texture and scissor
// rectangle, blended with straight alpha. Private to posable::render; GL thread only, like the
// renderer that owns it.

#include <render/ui_drawing.h>

#include <cstdint>
#include <string>
#include <vector>

#include "gl_object.h"
#include "pass.h"
#include "program.h"

namespace posable::render::detail {

class UiPass {
 public:
  std::string init(const Gl& gl);

  /// An RGBA8 texture (row 0 at the top, tightly packed) for UiCommand::texture, kept until the
  /// pass goes; 0 and `error` set when the size is impossible.
  std::uint32_t create_texture(const std::uint8_t* rgba, int width, int height,
                               int max_texture_size, std::string& error);

  /// Draws *frame.params.ui (when set) into the bound framebuffer and leaves blending, scissor
  /// and depth test off, depth writes on.
  void draw(const PassContext& frame);

 private:
  const Gl* gl_ = nullptr;
  Program program_;
  GlVertexArray vao_;
  GlBuffer vertex_buffer_;
  GlBuffer index_buffer_;
  std::vector<GlTexture> textures_;
};

}  // namespace posable::render::detail
