#pragma once
// The camera image behind everything: RGB(A) or YCbCr planes, each uploaded through a
// pixel-unpack buffer (orphaned every frame, so the frame never waits for the GPU to finish with
// the last image) and drawn as one full-view quad whose texture coordinates are the view's
// corners mapped back into the image by the camera's display transform; YCbCr becomes RGB in the
// fragment shader. A platform's camera texture (GL_TEXTURE_EXTERNAL_OES) is sampled where the
// platform maps the view's corners, with no upload. Private to posable::render; GL thread only.

#include <array>
#include <glm/glm.hpp>
#include <string>

#include "gl_object.h"
#include "pass.h"
#include "program.h"

namespace posable::render::detail {

class BackgroundPass {
 public:
  std::string init(const Gl& gl);

  /// Draws params.background when it is an image this path can show; otherwise leaves the clear
  /// colour. Depth test and depth writes are off afterwards.
  void draw(const PassContext& frame);

  /// Whether the context samples external textures (GLES with GL_OES_EGL_image_external_essl3).
  [[nodiscard]] bool draws_camera_texture() const { return texture_program_.id() != 0; }

 private:
  // One texture fed from CPU rows; its storage is remade when the size or channel count changes.
  struct PlaneTexture {
    GlTexture texture;
    GlBuffer pixel_buffer;
    int width = 0;
    int height = 0;
    int channels = 0;
  };
  void upload(PlaneTexture& plane, const std::uint8_t* data, int width, int height, int channels,
              int row_stride);
  bool upload_yuv(const YuvView& image);
  // Texture coordinates of the view's corners (bottom-left, bottom-right, top-left, top-right)
  // in an image of this size shown through the camera's display transform.
  static std::array<glm::vec2, 4> corner_uv(const PassContext& frame, int width, int height);
  void draw_quad(const PassContext& frame, Program& program, const std::array<glm::vec2, 4>& uv);

  const Gl* gl_ = nullptr;
  Program program_;
  Program yuv_program_;
  Program texture_program_;  // linked only where external textures can be sampled
  GlVertexArray empty_vao_;  // the quad's corners come from gl_VertexID
  PlaneTexture rgb_;
  PlaneTexture y_;
  PlaneTexture chroma_a_;
  PlaneTexture chroma_b_;
};

}  // namespace posable::render::detail
