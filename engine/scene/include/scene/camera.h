#pragma once
// Camera math shared by rendering and picking: intrinsics in pixels of the camera image (origin
// top left, +y down, as OpenCV and ARKit), a view that shows the image aspect-filled (scaled to
// cover, centred crop) after an optional rotation by a multiple of 90 degrees, and the GL
// projection that matches it. The camera looks down -Z with +Y up (OpenGL); poses are
// camera-to-world. Thread-safe: pure functions.

#include <glm/glm.hpp>

namespace posable::scene {

struct Intrinsics {
  float fx = 0.0f;
  float fy = 0.0f;
  float cx = 0.0f;
  float cy = 0.0f;
  int width = 0;  // image size in pixels
  int height = 0;
};

/// How the camera image is shown in a view of `size` pixels: rotated clockwise by
/// `rotation_degrees` (0, 90, 180 or 270; a phone held in portrait shows a landscape sensor image
/// rotated by 90), then aspect-filled.
struct ViewFit {
  glm::ivec2 size{0};
  int rotation_degrees = 0;
};

struct Camera {
  glm::mat4 camera_to_world{1.0f};
  Intrinsics intrinsics;
  ViewFit view;
  float near_plane = 0.01f;  // metres
  float far_plane = 100.0f;
  float pixels_per_mm = 6.0f;  // view pixel density, for touch targets in millimetres
};

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
};

/// Maps camera-image pixels to view pixels (both origin top left, +y down) for the aspect-fill
/// with rotation; the inverse maps view pixels back to image pixels.
glm::mat3 image_to_view(const Intrinsics& intrinsics, const ViewFit& view);

/// The GL projection (clip from camera space) whose viewport mapping puts camera-space points
/// exactly where image_to_view(project_with_intrinsics(point)) puts them in the view.
glm::mat4 projection_matrix(const Intrinsics& intrinsics, const ViewFit& view, float near_plane,
                            float far_plane);

/// The same projection for a camera.
glm::mat4 projection_matrix(const Camera& camera);

/// World to camera space (the inverse of camera_to_world).
glm::mat4 view_matrix(const Camera& camera);

/// View pixel position of a world point and its depth along the view axis (positive in front).
glm::vec3 project_to_view(const Camera& camera, const glm::vec3& world);

/// The world-space ray through a view pixel, starting at the camera centre.
Ray view_ray(const Camera& camera, const glm::vec2& view_pixel);

/// The world point under a view pixel at a given depth along the view axis.
glm::vec3 unproject_from_view(const Camera& camera, const glm::vec2& view_pixel, float depth);

}  // namespace posable::scene
