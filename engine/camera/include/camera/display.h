#pragma once
// How a camera image is shown in a view, as ARKit's ARFrame.displayTransform(for:viewportSize:)
// and ARCore's ArFrame_transformCoordinates2d describe it: rotated clockwise by a multiple of 90
// degrees (a phone held in portrait shows a landscape sensor image turned by 90), then
// aspect-filled (scaled to cover the view, centred, the overflow cropped). View pixels have their
// origin at the top left, +y down, pixel centres at integers, like image pixels. Thread-safe: pure
// functions.

#include <camera/intrinsics.h>

#include <glm/glm.hpp>

namespace posable::camera {

struct DisplayTransform {
  glm::ivec2 view_size{0};   // pixels
  int rotation_degrees = 0;  // 0, 90, 180 or 270, clockwise
};

/// Image pixel -> view pixel, homogeneous 2D, for an image of the intrinsics' size. The map is a
/// rotation by a multiple of 90 degrees times a uniform scale, plus a translation.
/// Preconditions: positive image and view sizes, rotation a multiple of 90.
glm::mat3 image_to_view(const Intrinsics& intrinsics, const DisplayTransform& display);

/// View pixel -> image pixel: the inverse of image_to_view.
glm::mat3 view_to_image(const Intrinsics& intrinsics, const DisplayTransform& display);

/// How many view pixels one image pixel spans (the uniform scale of image_to_view).
float display_scale(const Intrinsics& intrinsics, const DisplayTransform& display);

/// The part of the image the view shows, in normalized image coordinates (0..1, origin top left).
struct ImageRect {
  glm::vec2 min{0.0f};
  glm::vec2 max{1.0f};
};
ImageRect visible_image(const Intrinsics& intrinsics, const DisplayTransform& display);

}  // namespace posable::camera
