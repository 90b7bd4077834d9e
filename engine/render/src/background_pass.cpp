#include "background_pass.h"

#include <camera/display.h>

#include <algorithm>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>

#include "render_shaders.h"
#include "shader_modes.h"

namespace posable::render::detail {

namespace {

// GL_OES_EGL_image_external's target, which desktop GL headers need not define.
constexpr GLenum texture_external = 0x8D65;

bool has_extension(const Gl& gl, const char* name) {
  GLint count = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* e =
        reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (e != nullptr && std::strcmp(e, name) == 0) return true;
  }
  return false;
}

}  // namespace

std::string BackgroundPass::init(const Gl& gl) {
  gl_ = &gl;
  if (std::string e = program_.link(gl, shaders::fullscreen_vert, "fullscreen.vert",
                                    shaders::background_frag, "background.frag");
      !e.empty()) {
    return e;
  }
  if (std::string e = yuv_program_.link(gl, shaders::fullscreen_vert, "fullscreen.vert",
                                        shaders::background_yuv_frag, "background_yuv.frag");
      !e.empty()) {
    return e;
  }
  if (gl.gles && has_extension(gl, "GL_OES_EGL_image_external_essl3")) {
    if (std::string e =
            texture_program_.link(gl, shaders::fullscreen_vert, "fullscreen.vert",
                                  shaders::background_texture_frag, "background_texture.frag");
        !e.empty()) {
      return e;
    }
  }
  empty_vao_ = GlVertexArray(gl);
  for (PlaneTexture* p : {&rgb_, &y_, &chroma_a_, &chroma_b_}) {
    p->texture = GlTexture(gl);
    p->pixel_buffer = GlBuffer(gl);
  }
  return {};
}

void BackgroundPass::upload(PlaneTexture& plane, const std::uint8_t* data, int width, int height,
                            int channels, int row_stride) {
  static constexpr GLenum formats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
  static constexpr GLenum internals[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
  const GLenum format = formats[channels - 1];
  const Gl& gl = *gl_;
  gl.BindTexture(GL_TEXTURE_2D, plane.texture.id());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (width != plane.width || height != plane.height || channels != plane.channels) {
    gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internals[channels - 1]), width, height, 0,
                  format, GL_UNSIGNED_BYTE, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    plane.width = width;
    plane.height = height;
    plane.channels = channels;
  }
  const int row = width * channels;
  const auto bytes = static_cast<GLsizeiptr>(row_stride) * (height - 1) + row;
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, plane.pixel_buffer.id());
  gl.BufferData(GL_PIXEL_UNPACK_BUFFER, bytes, nullptr, GL_STREAM_DRAW);
  gl.BufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, bytes, data);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, row_stride / channels);
  gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, format, GL_UNSIGNED_BYTE, nullptr);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
}

namespace {

bool plane_ok(const YuvView::Plane& p, int width, int height, int pixel_stride) {
  return p.data != nullptr && p.width >= width && p.height >= height &&
         p.pixel_stride == pixel_stride && p.row_stride >= (width - 1) * pixel_stride + 1;
}

// How the chroma of a drawable image is laid out.
ShaderChroma chroma_layout(const YuvView& image) {
  if (image.cb.pixel_stride == 2 && image.cr.data == image.cb.data + 1) return ShaderChroma::CbCr;
  if (image.cb.pixel_stride == 2 && image.cb.data == image.cr.data + 1) return ShaderChroma::CrCb;
  return ShaderChroma::Planar;
}

}  // namespace

bool BackgroundPass::upload_yuv(const YuvView& image) {
  if (!can_draw_yuv(image)) return false;
  const Gl& gl = *gl_;
  const int cw = (image.y.width + 1) / 2;
  const int ch = (image.y.height + 1) / 2;
  gl.ActiveTexture(GL_TEXTURE0);
  upload(y_, image.y.data, image.y.width, image.y.height, 1, image.y.row_stride);
  gl.ActiveTexture(GL_TEXTURE1);
  if (chroma_layout(image) == ShaderChroma::Planar) {
    upload(chroma_a_, image.cb.data, cw, ch, 1, image.cb.row_stride);
    gl.ActiveTexture(GL_TEXTURE2);
    upload(chroma_b_, image.cr.data, cw, ch, 1, image.cr.row_stride);
  } else {
    upload(chroma_a_, std::min(image.cb.data, image.cr.data), cw, ch, 2, image.cb.row_stride);
    gl.ActiveTexture(GL_TEXTURE2);
    gl.BindTexture(GL_TEXTURE_2D, chroma_a_.texture.id());
  }
  gl.ActiveTexture(GL_TEXTURE0);
  return true;
}

std::array<glm::vec2, 4> BackgroundPass::corner_uv(const PassContext& frame, int width,
                                                   int height) {
  // The view corners (edges of the corner pixels) mapped back into the image give the texture
  // coordinates; the mapping is affine, so interpolating them across the quad is exact.
  const camera::Camera& cam = frame.params.camera;
  camera::Intrinsics k = cam.intrinsics;
  k.width = width;
  k.height = height;
  const glm::mat3 view_to_image = camera::view_to_image(k, cam.display);
  const auto vw = static_cast<float>(cam.display.view_size.x);
  const auto vh = static_cast<float>(cam.display.view_size.y);
  const glm::vec2 corners[4] = {
      {-0.5f, vh - 0.5f}, {vw - 0.5f, vh - 0.5f}, {-0.5f, -0.5f}, {vw - 0.5f, -0.5f}};
  std::array<glm::vec2, 4> uv;
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 p = view_to_image * glm::vec3(corners[i], 1.0f);
    uv[i] =
        (glm::vec2(p) + 0.5f) / glm::vec2(static_cast<float>(width), static_cast<float>(height));
  }
  return uv;
}

void BackgroundPass::draw_quad(const PassContext& frame, Program& program,
                               const std::array<glm::vec2, 4>& uv) {
  const Gl& gl = *gl_;
  gl.UseProgram(program.id());
  gl.Uniform2fv(program["u_corner_uv"], 4, glm::value_ptr(uv[0]));
  gl.Disable(GL_DEPTH_TEST);
  gl.DepthMask(GL_FALSE);
  gl.BindVertexArray(empty_vao_.id());
  gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  ++frame.stats.draw_calls;
}

void BackgroundPass::draw(const PassContext& frame) {
  const Gl& gl = *gl_;
  if (frame.params.camera_texture && frame.params.camera_texture->texture != 0 &&
      draws_camera_texture()) {
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(texture_external, frame.params.camera_texture->texture);
    gl.UseProgram(texture_program_.id());
    gl.Uniform1i(texture_program_["u_image"], 0);
    draw_quad(frame, texture_program_, frame.params.camera_texture->corner_uv);
    gl.BindTexture(texture_external, 0);
    return;
  }
  if (frame.params.background_yuv && upload_yuv(*frame.params.background_yuv)) {
    const YuvView& image = *frame.params.background_yuv;
    Program& p = yuv_program_;
    gl.UseProgram(p.id());
    gl.Uniform1i(p["u_y"], 0);
    gl.Uniform1i(p["u_chroma_a"], 1);
    gl.Uniform1i(p["u_chroma_b"], 2);
    gl.Uniform1i(p["u_chroma"], static_cast<int>(chroma_layout(image)));
    gl.Uniform1i(p["u_full_range"], image.full_range ? 1 : 0);
    gl.Uniform1i(p["u_bt709"], image.bt709 ? 1 : 0);
    draw_quad(frame, p, corner_uv(frame, image.y.width, image.y.height));
    return;
  }
  if (!frame.params.background) return;
  const ImageView& image = *frame.params.background;
  if (image.pixels == nullptr || image.width <= 0 || image.height <= 0 ||
      (image.channels != 3 && image.channels != 4) ||
      (image.stride_bytes != 0 && (image.stride_bytes < image.width * image.channels ||
                                   image.stride_bytes % image.channels != 0))) {
    return;  // not an image this path can show; the clear colour stays
  }
  gl.ActiveTexture(GL_TEXTURE0);
  upload(rgb_, image.pixels, image.width, image.height, image.channels,
         image.stride_bytes > 0 ? image.stride_bytes : image.width * image.channels);
  gl.UseProgram(program_.id());
  gl.Uniform1i(program_["u_image"], 0);
  draw_quad(frame, program_, corner_uv(frame, image.width, image.height));
}

}  // namespace posable::render::detail

namespace posable::render {

bool can_draw_yuv(const YuvView& image) {
  const int w = image.y.width;
  const int h = image.y.height;
  if (w <= 0 || h <= 0 || !detail::plane_ok(image.y, w, h, 1)) return false;
  const int cw = (w + 1) / 2;
  const int ch = (h + 1) / 2;
  const bool interleaved =
      image.cb.pixel_stride == 2 && image.cr.pixel_stride == 2 &&
      image.cb.row_stride == image.cr.row_stride &&
      (image.cr.data == image.cb.data + 1 || image.cb.data == image.cr.data + 1);
  if (interleaved) {
    // One two-channel texture over both: its rows must hold whole CbCr pairs.
    return detail::plane_ok(image.cb, cw, ch, 2) && detail::plane_ok(image.cr, cw, ch, 2) &&
           image.cb.row_stride % 2 == 0;
  }
  return detail::plane_ok(image.cb, cw, ch, 1) && detail::plane_ok(image.cr, cw, ch, 1);
}

}  // namespace posable::render
