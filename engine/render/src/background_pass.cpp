#include "background_pass.h"

#include <camera/display.h>

#include <glm/gtc/type_ptr.hpp>

#include "render_shaders.h"

namespace posable::render::detail {

std::string BackgroundPass::init(const Gl& gl) {
  gl_ = &gl;
  if (std::string e = program_.link(gl, shaders::fullscreen_vert, "fullscreen.vert",
                                    shaders::background_frag, "background.frag");
      !e.empty()) {
    return e;
  }
  empty_vao_ = GlVertexArray(gl);
  texture_ = GlTexture(gl);
  pixel_buffer_ = GlBuffer(gl);
  return {};
}

void BackgroundPass::upload(const ImageView& image) {
  const Gl& gl = *gl_;
  const GLenum format = image.channels == 3 ? GL_RGB : GL_RGBA;
  const GLenum internal = image.channels == 3 ? GL_RGB8 : GL_RGBA8;
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, texture_.id());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (image.width != width_ || image.height != height_ || image.channels != channels_) {
    gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), image.width, image.height, 0,
                  format, GL_UNSIGNED_BYTE, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    width_ = image.width;
    height_ = image.height;
    channels_ = image.channels;
  }
  const int row = image.width * image.channels;
  const int stride = image.stride_bytes > 0 ? image.stride_bytes : row;
  const auto bytes = static_cast<GLsizeiptr>(stride) * (image.height - 1) + row;
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, pixel_buffer_.id());
  gl.BufferData(GL_PIXEL_UNPACK_BUFFER, bytes, nullptr, GL_STREAM_DRAW);
  gl.BufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, bytes, image.pixels);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, stride / image.channels);
  gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, format, GL_UNSIGNED_BYTE,
                   nullptr);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
}

void BackgroundPass::draw(const PassContext& frame) {
  if (!frame.params.background) return;
  const ImageView& image = *frame.params.background;
  if (image.pixels == nullptr || image.width <= 0 || image.height <= 0 ||
      (image.channels != 3 && image.channels != 4) ||
      (image.stride_bytes != 0 && (image.stride_bytes < image.width * image.channels ||
                                   image.stride_bytes % image.channels != 0))) {
    return;  // not an image this path can show; the clear colour stays
  }
  upload(image);
  // The view corners (edges of the corner pixels) mapped back into the image give the texture
  // coordinates; the mapping is affine, so interpolating them across the quad is exact.
  const camera::Camera& cam = frame.params.camera;
  camera::Intrinsics k = cam.intrinsics;
  k.width = image.width;
  k.height = image.height;
  const glm::mat3 view_to_image = camera::view_to_image(k, cam.display);
  const auto vw = static_cast<float>(cam.display.view_size.x);
  const auto vh = static_cast<float>(cam.display.view_size.y);
  const glm::vec2 corners[4] = {
      {-0.5f, vh - 0.5f}, {vw - 0.5f, vh - 0.5f}, {-0.5f, -0.5f}, {vw - 0.5f, -0.5f}};
  glm::vec2 uv[4];
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 p = view_to_image * glm::vec3(corners[i], 1.0f);
    uv[i] = (glm::vec2(p) + 0.5f) /
            glm::vec2(static_cast<float>(image.width), static_cast<float>(image.height));
  }
  const Gl& gl = *gl_;
  gl.UseProgram(program_.id());
  gl.Uniform2fv(program_["u_corner_uv"], 4, glm::value_ptr(uv[0]));
  gl.Uniform1i(program_["u_image"], 0);
  gl.Disable(GL_DEPTH_TEST);
  gl.DepthMask(GL_FALSE);
  gl.BindVertexArray(empty_vao_.id());
  gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  ++frame.stats.draw_calls;
}

}  // namespace posable::render::detail
