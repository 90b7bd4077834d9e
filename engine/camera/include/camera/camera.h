#pragma once
// A camera as drawing and picking see it: pose (camera-to-world), intrinsics of the camera image,
// how that image is shown in the view, clip planes and the view's pixel density. One projection
// serves the GL renderer, picking, dragging and the AR hit test, so what is drawn, what is
// touched and where a model is placed agree to the pixel. World right-handed, metres, +Y up;
// camera +X right, +Y up, looking down -Z (OpenGL). Thread-safe: pure functions.

#include <camera/display.h>
#include <camera/intrinsics.h>

#include <glm/glm.hpp>

namespace posable::camera {

struct Camera {
  glm::mat4 camera_to_world{1.0f};
  Intrinsics intrinsics;
  DisplayTransform display;
  float near_plane = 0.01f;  // metres
  float far_plane = 100.0f;
  float pixels_per_mm = 6.0f;  // view pixel density, for touch targets in millimetres
};

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
};

/// The GL projection (clip from camera space) whose viewport mapping over a viewport of
/// display.view_size puts camera-space points exactly where image_to_view(project(point)) puts
/// them in the view. With a view the size of the image and no rotation the full image spans NDC
/// [-1, 1] (left edge -1, top edge +1). Depth maps the near plane to -1 and the far one to +1.
glm::mat4 projection_matrix(const Intrinsics& intrinsics, const DisplayTransform& display,
                            float near_plane, float far_plane);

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

/// On-screen size in view pixels of a world length `world_length` (metres) seen face-on at depth
/// `depth` (metres along the view axis), using the mean focal length and the display's scale. It
/// is exact for a length across the view axis near the image centre and the one size used for a
/// sphere's drawn radius, so drawing and picking agree on how big a handle looks.
/// Precondition: depth > 0 and the camera has valid intrinsics and view size.
float projected_size(const Camera& camera, float world_length, float depth);

}  // namespace posable::camera
