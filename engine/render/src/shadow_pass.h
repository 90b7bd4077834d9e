#pragma once
// A soft ground shadow under the model: one blob per handle (or one for an unrigged model) on the
// ground plane, fading with height. The blobs' MAX collects in the view's alpha channel, one
// full-view pass darkens the colour by it, and alpha goes back to opaque. Private to
// posable::render; GL thread only.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "gl_object.h"
#include "pass.h"
#include "program.h"

namespace posable::render::detail {

class ShadowPass {
 public:
  std::string init(const Gl& gl);

  /// Draws the shadow of frame.model on frame.params.plane (when there is one). Leaves depth test,
  /// depth writes and blending off.
  void draw(const PassContext& frame);

 private:
  struct Blob {
    glm::vec4 foot_and_radius;
    float strength;
  };

  const Gl* gl_ = nullptr;
  Program blob_program_;
  Program darken_program_;
  GlVertexArray blob_vao_;
  GlBuffer blob_buffer_;
  GlVertexArray empty_vao_;
  std::vector<Blob> blobs_;
};

}  // namespace posable::render::detail
