#pragma once
// How a camera image is shown in a view (ARKit ARFrame.displayTransform(for:viewportSize:),
// ARCore ArFrame_transformCoordinates2d): rotated clockwise by a multiple of 90 degrees, then
// aspect-filled (scaled to cover the view, centred, the overflow cropped); and the hit test from a
// view point onto detected planes. Thread-safe: pure functions.

#include <ar/frame.h>

#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace posable::ar {

struct DisplayTransform {
  glm::ivec2 view_size{0};   // pixels
  int rotation_degrees = 0;  // 0, 90, 180 or 270, clockwise
  /// Image pixel (origin top left, +y down) -> view pixel, homogeneous 2D.
  glm::mat3 image_to_view{1.0f};
  glm::mat3 view_to_image{1.0f};
  /// The visible part of the image in normalized image coordinates (0..1, origin top left):
  /// min corner and max corner.
  glm::vec2 crop_min{0.0f};
  glm::vec2 crop_max{1.0f};
};

/// The transform for an image of the intrinsics' size shown in a view of `view_size` pixels after
/// a clockwise rotation by `rotation_degrees` (a phone held in portrait shows a landscape sensor
/// image rotated by 90). Preconditions: positive sizes, rotation a multiple of 90.
DisplayTransform display_transform(const Intrinsics& intrinsics, glm::ivec2 view_size,
                                   int rotation_degrees);

struct HitResult {
  int plane_id = 0;
  glm::vec3 position{0.0f};      // world, metres
  glm::mat4 hit_to_world{1.0f};  // at position, oriented as the plane (+Y its normal)
  float distance = 0.0f;         // from the camera centre, metres
};

/// Casts the ray through a view pixel of the frame's camera onto the frame's planes (within their
/// extents, front side or back) and returns the nearest hit, or nothing.
std::optional<HitResult> hit_test(const CameraFrame& frame, const DisplayTransform& display,
                                  const glm::vec2& view_pixel);

}  // namespace posable::ar
