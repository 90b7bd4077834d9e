#include <editor/placement.h>

#include <algorithm>
#include <cmath>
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

Placement placement_in_view(const scene::Model& model, const glm::vec3& ground,
                            const camera::Camera& camera, glm::vec2 free_size, float view_share) {
  constexpr float min_metres = 0.03f;
  constexpr float max_metres = 2.0f;
  // A three-quarter view: the front 35 degrees off the line to the camera, or 60 for a model
  // longer than it is wide (an animal, a car), whose length would otherwise point at the camera.
  const auto [lo, hi] = model.bounds();
  const float off_front = hi.z - lo.z > hi.x - lo.x ? 1.05f : 0.61f;
  Placement placement;
  placement.position = ground;
  const glm::vec3 eye(camera.camera_to_world[3]);
  const glm::vec3 to_eye = eye - ground;
  if (std::abs(to_eye.x) + std::abs(to_eye.z) > 0.0f) {
    placement.yaw = std::atan2(to_eye.x, to_eye.z) + off_front;
  }
  const camera::Intrinsics& k = camera.intrinsics;
  const glm::vec2 view(camera.display.view_size);
  if (!(free_size.x > 0.0f && free_size.y > 0.0f)) free_size = view;
  float field = 0.5f;  // metres across at the model's distance, when the intrinsics are unknown
  const float depth = camera::project_to_view(camera, ground).z;
  if (k.fx > 0.0f && k.fy > 0.0f && k.width > 0 && k.height > 0 && view.x > 0.0f && view.y > 0.0f &&
      depth > 0.0f) {
    // What the view shows of the image (aspect fill crops it), at the model's depth.
    field = std::min(free_size.x, free_size.y) / camera::projected_size(camera, 1.0f, depth);
  } else if (k.fx > 0.0f && k.fy > 0.0f && k.width > 0 && k.height > 0) {
    field = glm::length(to_eye) *
            std::min(static_cast<float>(k.width) / k.fx, static_cast<float>(k.height) / k.fy);
  }
  placement.scale = fit_scale(model, std::clamp(view_share * field, min_metres, max_metres));
  return placement;
}

}  // namespace posable::editor
