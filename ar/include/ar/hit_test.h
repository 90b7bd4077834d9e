#pragma once
// The AR hit test: from a view pixel onto the planes a frame has detected, as ARKit's raycast and
// ARCore's ArFrame_hitTest do for planes. The view shows the frame's image through a
// camera::DisplayTransform (rotation, aspect fill), the same one the renderer and picking use.
// Thread-safe: pure functions.

#include <ar/frame.h>
#include <camera/camera.h>

#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace posable::ar {

struct HitResult {
  int plane_id = 0;
  glm::vec3 position{0.0f};      // world, metres
  glm::mat4 hit_to_world{1.0f};  // at position, oriented as the plane (+Y its normal)
  float distance = 0.0f;         // from the camera centre, metres
};

/// The nearest hit of a world ray on `planes` (within their extents, front side or back), or
/// nothing.
std::optional<HitResult> hit_test(const std::vector<Plane>& planes, const camera::Ray& ray);

/// Casts the ray through a view pixel of the frame's camera (its pose and intrinsics, shown
/// through `display`) onto the frame's planes. Nothing while tracking has no pose.
std::optional<HitResult> hit_test(const CameraFrame& frame, const camera::DisplayTransform& display,
                                  const glm::vec2& view_pixel);

}  // namespace posable::ar
