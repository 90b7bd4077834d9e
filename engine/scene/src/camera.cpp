#include <scene/camera.h>

#include <algorithm>
#include <cassert>

namespace posable::scene {
namespace {

// Pixel centres sit at integer coordinates (OpenCV), so an image of width W spans [-0.5, W-0.5].
// The fit works on edge coordinates (centre + 0.5), where rotation and scaling are exact.
glm::mat3 translate2(float x, float y) {
  glm::mat3 m(1.0f);
  m[2] = glm::vec3(x, y, 1.0f);
  return m;
}

glm::mat3 scale2(float s) {
  glm::mat3 m(s);
  m[2][2] = 1.0f;
  return m;
}

// Clockwise rotation of an image of size (w, h) by `degrees`, in edge coordinates.
glm::mat3 rotate_image(int degrees, float w, float h) {
  glm::mat3 m(1.0f);
  switch (((degrees % 360) + 360) % 360) {
    case 90:  // (x, y) -> (h - y, x)
      m = glm::mat3(glm::vec3(0, 1, 0), glm::vec3(-1, 0, 0), glm::vec3(h, 0, 1));
      break;
    case 180:  // (x, y) -> (w - x, h - y)
      m = glm::mat3(glm::vec3(-1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(w, h, 1));
      break;
    case 270:  // (x, y) -> (y, w - x)
      m = glm::mat3(glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::vec3(0, w, 1));
      break;
    default:
      assert(degrees % 360 == 0 && "rotation must be a multiple of 90 degrees");
      break;
  }
  return m;
}

}  // namespace

glm::mat3 image_to_view(const Intrinsics& intrinsics, const ViewFit& view) {
  assert(intrinsics.width > 0 && intrinsics.height > 0 && view.size.x > 0 && view.size.y > 0);
  const auto w = static_cast<float>(intrinsics.width);
  const auto h = static_cast<float>(intrinsics.height);
  const bool quarter = ((view.rotation_degrees % 180) + 180) % 180 == 90;
  const float rw = quarter ? h : w;
  const float rh = quarter ? w : h;
  const auto vw = static_cast<float>(view.size.x);
  const auto vh = static_cast<float>(view.size.y);
  const float s = std::max(vw / rw, vh / rh);
  return translate2(-0.5f, -0.5f) * translate2(0.5f * (vw - s * rw), 0.5f * (vh - s * rh)) *
         scale2(s) * rotate_image(view.rotation_degrees, w, h) * translate2(0.5f, 0.5f);
}

glm::mat4 projection_matrix(const Intrinsics& intrinsics, const ViewFit& view, float near_plane,
                            float far_plane) {
  // Camera point (x, y, z, 1) to homogeneous image pixels (u w, v w, w) with w = -z.
  const glm::mat4x3 to_image(glm::vec3(intrinsics.fx, 0.0f, 0.0f),
                             glm::vec3(0.0f, -intrinsics.fy, 0.0f),
                             glm::vec3(-intrinsics.cx, -intrinsics.cy, -1.0f), glm::vec3(0.0f));
  // View pixel centres to NDC: the left edge (-0.5) maps to -1, the top edge to +1.
  const auto vw = static_cast<float>(view.size.x);
  const auto vh = static_cast<float>(view.size.y);
  const glm::mat3 to_ndc(glm::vec3(2.0f / vw, 0.0f, 0.0f), glm::vec3(0.0f, -2.0f / vh, 0.0f),
                         glm::vec3(1.0f / vw - 1.0f, 1.0f - 1.0f / vh, 1.0f));
  const glm::mat4x3 xyw = to_ndc * image_to_view(intrinsics, view) * to_image;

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
  return projection_matrix(camera.intrinsics, camera.view, camera.near_plane, camera.far_plane);
}

glm::mat4 view_matrix(const Camera& camera) { return glm::inverse(camera.camera_to_world); }

glm::vec3 project_to_view(const Camera& camera, const glm::vec3& world) {
  const glm::vec3 c = glm::vec3(view_matrix(camera) * glm::vec4(world, 1.0f));
  const float depth = -c.z;
  const Intrinsics& k = camera.intrinsics;
  const glm::vec3 image(k.fx * c.x / depth + k.cx, -k.fy * c.y / depth + k.cy, 1.0f);
  const glm::vec3 view = image_to_view(k, camera.view) * image;
  return {view.x, view.y, depth};
}

namespace {

// Camera-space point at unit depth under a view pixel.
glm::vec3 camera_direction(const Camera& camera, const glm::vec2& view_pixel) {
  const Intrinsics& k = camera.intrinsics;
  const glm::vec3 image =
      glm::inverse(image_to_view(k, camera.view)) * glm::vec3(view_pixel, 1.0f);
  return {(image.x - k.cx) / k.fx, -(image.y - k.cy) / k.fy, -1.0f};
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

}  // namespace posable::scene
