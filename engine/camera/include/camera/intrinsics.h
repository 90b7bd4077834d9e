#pragma once
// Pinhole intrinsics in pixels of the camera image: origin at the top left, +y down, pixel centres
// at integer coordinates (OpenCV, ARKit, ARCore). Camera space has +X right, +Y up and looks down
// -Z (OpenGL). Images are pinhole: any lens distortion is removed before a frame leaves a source.
// Thread-safe: pure functions.

#include <glm/glm.hpp>

namespace posable::camera {

struct Intrinsics {
  float fx = 0.0f;
  float fy = 0.0f;
  float cx = 0.0f;
  float cy = 0.0f;
  int width = 0;  // image size in pixels
  int height = 0;
};

/// Image pixel of a camera-space point. Precondition: the point is in front (z < 0).
glm::vec2 project(const Intrinsics& intrinsics, const glm::vec3& camera_point);

/// Camera-space direction through an image pixel, scaled to z = -1 (so multiplying by a depth
/// gives the point at that depth).
glm::vec3 unproject(const Intrinsics& intrinsics, const glm::vec2& pixel);

}  // namespace posable::camera
