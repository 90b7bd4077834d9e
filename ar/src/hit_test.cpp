#include <ar/hit_test.h>

#include <cmath>

namespace posable::ar {

std::optional<HitResult> hit_test(const std::vector<Plane>& planes, const camera::Ray& ray) {
  std::optional<HitResult> best;
  for (const Plane& plane : planes) {
    const glm::vec3 centre(plane.center_to_world[3]);
    const glm::vec3 normal = glm::normalize(glm::vec3(plane.center_to_world[1]));
    const float denom = glm::dot(normal, ray.direction);
    if (std::abs(denom) < 1e-6f) continue;
    const float t = glm::dot(centre - ray.origin, normal) / denom;
    if (t <= 0.0f) continue;
    const glm::vec3 p = ray.origin + t * ray.direction;
    const glm::vec3 local = glm::vec3(glm::inverse(plane.center_to_world) * glm::vec4(p, 1.0f));
    if (std::abs(local.x) > 0.5f * plane.extent.x || std::abs(local.z) > 0.5f * plane.extent.y) {
      continue;
    }
    if (best && best->distance <= t) continue;
    HitResult hit;
    hit.plane_id = plane.id;
    hit.position = p;
    hit.hit_to_world = plane.center_to_world;
    hit.hit_to_world[3] = glm::vec4(p, 1.0f);
    hit.distance = t;
    best = hit;
  }
  return best;
}

std::optional<HitResult> hit_test(const CameraFrame& frame, const camera::DisplayTransform& display,
                                  const glm::vec2& view_pixel) {
  if (!frame.tracking.has_pose() || frame.intrinsics.fx <= 0.0f) return std::nullopt;
  camera::Camera cam;
  cam.camera_to_world = frame.camera_to_world;
  cam.intrinsics = frame.intrinsics;
  cam.display = display;
  return hit_test(frame.planes, camera::view_ray(cam, view_pixel));
}

}  // namespace posable::ar
