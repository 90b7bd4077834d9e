#include <posing/handle_pick.h>

#include <algorithm>
#include <cmath>

#include <posing/joint_drag.h>
#include <scene/handle_size.h>

namespace posable::posing {

Pick pick_handle(const scene::Skeleton& skeleton, const std::vector<glm::mat4>& globals,
                 const glm::mat4& model_to_world, const camera::Camera& camera,
                 const glm::vec2& view_pixel, const PickOptions& options) {
  Pick best;
  if (globals.size() != skeleton.joints.size() || camera.display.view_size.x <= 0 ||
      camera.display.view_size.y <= 0 || camera.intrinsics.width <= 0 ||
      camera.intrinsics.height <= 0) {
    return best;
  }
  const float world_scale = std::cbrt(std::abs(glm::determinant(glm::mat3(model_to_world))));
  const float target_mm = options.min_target_mm * camera.pixels_per_mm;
  const float min_radius =
      std::max(0.5f * target_mm, std::min(std::max(options.touch_radius, 0.0f), target_mm));
  const std::vector<float> radii = scene::handle_radii(skeleton);

  struct Candidate {
    int joint;
    float distance;
    float depth;
  };
  // Two passes over the candidates without allocating: the nearest screen distance first, then
  // the nearest depth among those within the tie band of it.
  float nearest = INFINITY;
  const auto candidate = [&](std::size_t j, Candidate& out) {
    const glm::vec3 world = joint_world_position(globals, model_to_world, static_cast<int>(j));
    const glm::vec3 projected = camera::project_to_view(camera, world);
    if (!(projected.z > camera.near_plane) || !std::isfinite(projected.x) ||
        !std::isfinite(projected.y)) {
      return false;
    }
    const float drawn = camera::projected_size(camera, radii[j] * world_scale, projected.z);
    const float distance = glm::length(glm::vec2(projected) - view_pixel);
    if (!(distance <= std::max(drawn, min_radius))) return false;
    out = {static_cast<int>(j), distance, projected.z};
    return true;
  };
  Candidate c{};
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    if (candidate(j, c)) nearest = std::min(nearest, c.distance);
  }
  if (!std::isfinite(nearest)) return best;
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    if (!candidate(j, c) || c.distance > nearest + options.tie_pixels) continue;
    if (!best.hit() || c.depth < best.depth ||
        (c.depth == best.depth && c.distance < best.screen_distance)) {
      best = {c.joint, c.distance, c.depth};
    }
  }
  return best;
}

}  // namespace posable::posing
