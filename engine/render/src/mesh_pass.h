#pragma once
// The model: GPU skinning from the joint palette (linear blend or dual quaternions, skinning.glsl),
// base colour x texture x vertex colour lit by the frame's light estimate, or a weight view.
// Opaque and masked materials first, blended ones after. In pose mode a depth pre-pass keeps only
// the nearest surface, which is then drawn see-through, so the handles inside show without the
// model's own layers sorting wrongly. Private to posable::render; GL thread only.

#include <string>

#include "pass.h"
#include "program.h"

namespace posable::render::detail {

class MeshPass {
 public:
  std::string init(const Gl& gl);

  /// Draws frame.model (when params.draw_model). Leaves depth test on, depth writes on and
  /// blending off.
  void draw(const PassContext& frame);

 private:
  enum class Layer { DepthOnly, Opaque, Blended };
  void draw_meshes(const PassContext& frame, Layer layer, float opacity);

  const Gl* gl_ = nullptr;
  Program program_;
};

}  // namespace posable::render::detail
