#pragma once
// The camera image behind everything: uploaded through a pixel-unpack buffer (orphaned every
// frame, so the frame never waits for the GPU to finish with the last image) and drawn as one
// full-view quad whose texture coordinates are the view's corners mapped back into the image by
// the camera's display transform. Private to posable::render; GL thread only.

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
  void upload(const ImageView& image);

  const Gl* gl_ = nullptr;
  Program program_;
  GlVertexArray empty_vao_;  // the quad's corners come from gl_VertexID
  GlTexture texture_;
  GlBuffer pixel_buffer_;
  int width_ = 0;
  int height_ = 0;
  int channels_ = 0;
};

}  // namespace posable::render::detail
