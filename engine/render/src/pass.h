#pragma once
// What every pass of one frame is given. The renderer (renderer.cpp) conducts the passes in order
// (background, shadow, mesh, handles, then the app's user interface over them), each into the
// bound framebuffer with the viewport already set; a pass sets the GL state it needs and counts
// its draw calls in `stats`. Private to posable::render; GL thread only.

#include <render/renderer.h>

#include <cmath>
#include <glm/glm.hpp>

namespace posable::render::detail {

class GpuModel;

struct PassContext {
  const FrameParams& params;
  const GpuModel& model;
  glm::mat4 view_proj{1.0f};  // world to clip, from params.camera
  DrawStats& stats;
};

/// The uniform scale of a placement (the cube root of its determinant's magnitude).
inline float uniform_scale(const glm::mat4& model_to_world) {
  return std::cbrt(std::abs(glm::determinant(glm::mat3(model_to_world))));
}

}  // namespace posable::render::detail
