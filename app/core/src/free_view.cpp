#include "free_view.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace posable::app {
namespace {

float area(const glm::vec4& r) { return std::max(0.0f, r.z - r.x) * std::max(0.0f, r.w - r.y); }

}  // namespace

glm::vec4 free_view_rect(glm::vec2 view, const SafeArea& safe,
                         const std::vector<glm::vec4>& windows) {
  const glm::vec4 whole(safe.left, safe.top, view.x - safe.right, view.y - safe.bottom);
  glm::vec4 free = whole;
  for (const glm::vec4& w : windows) {
    const bool overlaps = w.x < free.z && w.z > free.x && w.y < free.w && w.w > free.y;
    if (!overlaps) continue;
    const std::array<glm::vec4, 4> sides = {glm::vec4(free.x, free.y, w.x, free.w),   // left of it
                                            glm::vec4(w.z, free.y, free.z, free.w),   // right of it
                                            glm::vec4(free.x, free.y, free.z, w.y),   // above it
                                            glm::vec4(free.x, w.w, free.z, free.w)};  // below it
    glm::vec4 best(0.0f);
    for (const glm::vec4& s : sides) {
      if (area(s) > area(best)) best = s;
    }
    if (area(best) <= 0.0f) return whole;
    free = best;
  }
  return free;
}

glm::vec3 nearest_on_plane(const ar::Plane& plane, const camera::Ray& ray) {
  const glm::mat4 to_plane = glm::inverse(plane.center_to_world);
  const glm::vec3 origin(to_plane * glm::vec4(ray.origin, 1.0f));
  const glm::vec3 direction(to_plane * glm::vec4(ray.direction, 0.0f));
  glm::vec2 on(0.0f);  // plane X and Z
  if (std::abs(direction.y) > 1e-6f) {
    const float t = -origin.y / direction.y;
    if (t > 0.0f) {
      const glm::vec2 half = 0.5f * plane.extent;
      on = glm::clamp(glm::vec2(origin.x + t * direction.x, origin.z + t * direction.z), -half,
                      half);
    }
  }
  return glm::vec3(plane.center_to_world * glm::vec4(on.x, 0.0f, on.y, 1.0f));
}

}  // namespace posable::app
