#include <camera/camera.h>

namespace posable::camera {

glm::mat4 projection_matrix(const Intrinsics& intrinsics, const DisplayTransform& display,
                            float near_plane, float far_plane) {
  // Camera point (x, y, z, 1) to homogeneous image pixels (u w, v w, w) with w = -z.
  const glm::mat4x3 to_image(glm::vec3(intrinsics.fx, 0.0f, 0.0f),
                             glm::vec3(0.0f, -intrinsics.fy, 0.0f),
                             glm::vec3(-intrinsics.cx, -intrinsics.cy, -1.0f), glm::vec3(0.0f));
  // View pixel centres to NDC: the left edge (-0.5) maps to -1, the top edge to +1.
  const auto vw = static_cast<float>(display.view_size.x);
  const auto vh = static_cast<float>(display.view_size.y);
  const glm::mat3 to_ndc(glm::vec3(2.0f / vw, 0.0f, 0.0f), glm::vec3(0.0f, -2.0f / vh, 0.0f),
                         glm::vec3(1.0f / vw - 1.0f, 1.0f - 1.0f / vh, 1.0f));
  const glm::mat4x3 xyw = to_ndc * image_to_view(intrinsics, display) * to_image;

  glm::mat4 p(0.0f);
  const float n = near_plane;
  const float f = far_plane;
  for (int c = 0; c < 4; ++c) {
    p[c][0] = xyw[c][0];
    p[c][1] = xyw[c][1];
    p[c][3] = xyw[c][2];
  }
  p[2][2] = -(f + n) / (f - n);
  p[3][2] = -2.0f * f * n / (f - n);
  return p;
}

glm::mat4 projection_matrix(const Camera& camera) {
  return projection_matrix(camera.intrinsics, camera.display, camera.near_plane, camera.far_plane);
}

glm::mat4 view_matrix(const Camera& camera) { return glm::inverse(camera.camera_to_world); }

glm::vec3 project_to_view(const Camera& camera, const glm::vec3& world) {
  const glm::vec3 c = glm::vec3(view_matrix(camera) * glm::vec4(world, 1.0f));
  const glm::vec3 image(project(camera.intrinsics, c), 1.0f);
  const glm::vec3 view = image_to_view(camera.intrinsics, camera.display) * image;
  return {view.x, view.y, -c.z};
}

namespace {

// Camera-space point at unit depth under a view pixel.
glm::vec3 camera_direction(const Camera& camera, const glm::vec2& view_pixel) {
  const glm::vec3 image =
      view_to_image(camera.intrinsics, camera.display) * glm::vec3(view_pixel, 1.0f);
  return unproject(camera.intrinsics, glm::vec2(image));  // the map is affine: image.z is 1
}

}  // namespace

Ray view_ray(const Camera& camera, const glm::vec2& view_pixel) {
  const glm::vec3 d = camera_direction(camera, view_pixel);
  return {glm::vec3(camera.camera_to_world[3]),
          glm::normalize(glm::mat3(camera.camera_to_world) * d)};
}

glm::vec3 unproject_from_view(const Camera& camera, const glm::vec2& view_pixel, float depth) {
  const glm::vec3 d = camera_direction(camera, view_pixel) * depth;
  return glm::vec3(camera.camera_to_world * glm::vec4(d, 1.0f));
}

float projected_size(const Camera& camera, float world_length, float depth) {
  const float focal = 0.5f * (camera.intrinsics.fx + camera.intrinsics.fy);
  return display_scale(camera.intrinsics, camera.display) * focal * world_length / depth;
}

}  // namespace posable::camera
