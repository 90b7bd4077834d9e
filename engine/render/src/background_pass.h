#pragma once
// The camera image behind everything: RGB(A) or YCbCr planes, each uploaded through a
// pixel-unpack buffer (orphaned every frame, so the frame never waits for the GPU to finish with
// the last image) and drawn as one full-view quad whose texture coordinates are the view's
// corners mapped back into the image by the camera's display transform; YCbCr becomes RGB in the
// fragment shader. Private to posable::render; GL thread only.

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
  void draw_quad(const PassContext& frame, Program& program, int width, int height);

  const Gl* gl_ = nullptr;
  Program program_;
  Program yuv_program_;
  GlVertexArray empty_vao_;  // the quad's corners come from gl_VertexID
  PlaneTexture rgb_;
  PlaneTexture y_;
  PlaneTexture chroma_a_;
  PlaneTexture chroma_b_;
};

}  // namespace posable::render::detail
