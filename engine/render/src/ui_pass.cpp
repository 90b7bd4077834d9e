#include "ui_pass.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "render_shaders.h"

namespace posable::render::detail {

std::string UiPass::init(const Gl& gl) {
  gl_ = &gl;
  if (std::string e = program_.link(gl, shaders::ui_vert, "ui.vert", shaders::ui_frag, "ui.frag");
      !e.empty()) {
    return e;
  }
  vao_ = GlVertexArray(gl);
  vertex_buffer_ = GlBuffer(gl);
  index_buffer_ = GlBuffer(gl);
  gl.BindVertexArray(vao_.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer_.id());
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(UiVertex),
                         buffer_offset(offsetof(UiVertex, position)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(UiVertex),
                         buffer_offset(offsetof(UiVertex, uv)));
  gl.EnableVertexAttribArray(2);
  gl.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(UiVertex),
                         buffer_offset(offsetof(UiVertex, color)));
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_.id());
  gl.BindVertexArray(0);
  return {};
}

std::uint32_t UiPass::create_texture(const std::uint8_t* rgba, int width, int height,
                                     int max_texture_size, std::string& error) {
  if (rgba == nullptr || width <= 0 || height <= 0 || width > max_texture_size ||
      height > max_texture_size) {
    error = "cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
            " interface texture (this GPU allows up to " + std::to_string(max_texture_size) + ")";
    return 0;
  }
  const Gl& gl = *gl_;
  GlTexture texture(gl);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, texture.id());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  textures_.push_back(std::move(texture));
  return textures_.back().id();
}

void UiPass::draw(const PassContext& frame) {
  if (frame.params.ui == nullptr) return;
  const UiDrawing& drawing = *frame.params.ui;
  const glm::ivec2 view_size = frame.params.camera.display.view_size;
  if (drawing.empty() || view_size.x <= 0 || view_size.y <= 0) return;
  const Gl& gl = *gl_;
  gl.Enable(GL_BLEND);
  gl.BlendEquation(GL_FUNC_ADD);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_DEPTH_TEST);
  gl.DepthMask(GL_FALSE);
  gl.Enable(GL_SCISSOR_TEST);
  gl.UseProgram(program_.id());
  gl.Uniform2fv(program_["u_view_size"], 1, &glm::vec2(view_size)[0]);
  gl.Uniform1i(program_["u_texture"], 0);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindVertexArray(vao_.id());
  for (const UiList& list : drawing) {
    if (list.vertices.empty() || list.indices.empty()) continue;
    gl.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer_.id());
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(list.vertices.size() * sizeof(UiVertex)),
                  list.vertices.data(), GL_STREAM_DRAW);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(list.indices.size() * sizeof(std::uint16_t)),
                  list.indices.data(), GL_STREAM_DRAW);
    for (const UiCommand& c : list.commands) {
      const std::size_t end = std::size_t{c.first_index} + c.index_count;
      if (c.index_count == 0 || end > list.indices.size()) continue;
      // GL's scissor box counts rows from the bottom.
      const float x0 = std::clamp(c.clip.x, 0.0f, static_cast<float>(view_size.x));
      const float y0 = std::clamp(c.clip.y, 0.0f, static_cast<float>(view_size.y));
      const float x1 = std::clamp(c.clip.z, 0.0f, static_cast<float>(view_size.x));
      const float y1 = std::clamp(c.clip.w, 0.0f, static_cast<float>(view_size.y));
      if (x1 <= x0 || y1 <= y0) continue;
      gl.Scissor(static_cast<GLint>(std::floor(x0)),
                 static_cast<GLint>(std::floor(static_cast<float>(view_size.y) - y1)),
                 static_cast<GLsizei>(std::ceil(x1 - x0)),
                 static_cast<GLsizei>(std::ceil(y1 - y0)));
      gl.BindTexture(GL_TEXTURE_2D, c.texture);
      gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(c.index_count), GL_UNSIGNED_SHORT,
                      buffer_offset(std::size_t{c.first_index} * sizeof(std::uint16_t)));
      ++frame.stats.draw_calls;
    }
  }
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_BLEND);
  gl.DepthMask(GL_TRUE);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

}  // namespace posable::render::detail
