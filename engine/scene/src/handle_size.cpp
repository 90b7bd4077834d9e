#include <scene/handle_size.h>

#include <algorithm>
#include <cmath>

namespace posable::scene {

std::vector<float> handle_radii(const Skeleton& skeleton) {
  if (skeleton.joints.empty()) return {};
  glm::vec3 lo(INFINITY);
  glm::vec3 hi(-INFINITY);
  for (const Joint& j : skeleton.joints) {
    const float r = std::isfinite(j.radius) ? std::max(j.radius, 0.0f) : 0.0f;
    lo = glm::min(lo, j.rest_position - r);
    hi = glm::max(hi, j.rest_position + r);
  }
  const float cap = handle_cap * glm::length(hi - lo);
  std::vector<float> radii;
  radii.reserve(skeleton.joints.size());
  for (const Joint& j : skeleton.joints) {
    const float r = std::isfinite(j.radius) ? std::max(j.radius, 0.0f) : 0.0f;
    radii.push_back(std::min(handle_shrink * r, cap));
  }
  return radii;
}

}  // namespace posable::scene
