#include <editor/placement.h>

#include <algorithm>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace posable::editor {

glm::vec3 base_centre(const scene::Model& model) {
  const auto [lo, hi] = model.bounds();
  return {0.5f * (lo.x + hi.x), lo.y, 0.5f * (lo.z + hi.z)};
}

glm::mat4 placement_matrix(const Placement& placement, const glm::vec3& base) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), placement.position);
  m = glm::rotate(m, placement.yaw, glm::vec3(0.0f, 1.0f, 0.0f));
  m = glm::scale(m, glm::vec3(placement.scale));
  return glm::translate(m, -base);
}

float fit_scale(const scene::Model& model, float size_metres) {
  const auto [lo, hi] = model.bounds();
  const glm::vec3 size = hi - lo;
  const float largest = std::max({size.x, size.y, size.z});
  return largest > 0.0f ? size_metres / largest : 1.0f;
}

}  // namespace posable::editor
