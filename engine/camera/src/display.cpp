#include <camera/display.h>

#include <algorithm>
#include <cassert>
#include <limits>

namespace posable::camera {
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

int normalized_degrees(int degrees) { return ((degrees % 360) + 360) % 360; }

// Clockwise rotation of an image of size (w, h) by `degrees`, in edge coordinates.
glm::mat3 rotate_image(int degrees, float w, float h) {
  switch (normalized_degrees(degrees)) {
    case 90:  // (x, y) -> (h - y, x)
      return {glm::vec3(0, 1, 0), glm::vec3(-1, 0, 0), glm::vec3(h, 0, 1)};
    case 180:  // (x, y) -> (w - x, h - y)
      return {glm::vec3(-1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(w, h, 1)};
    case 270:  // (x, y) -> (y, w - x)
      return {glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::vec3(0, w, 1)};
    default:
      assert(degrees % 360 == 0 && "rotation must be a multiple of 90 degrees");
      return glm::mat3(1.0f);
  }
}

// The image's size once rotated, and the scale that makes it cover the view.
struct Fit {
  float rotated_width;
  float rotated_height;
  float scale;
};

Fit fit(const Intrinsics& intrinsics, const DisplayTransform& display) {
  assert(intrinsics.width > 0 && intrinsics.height > 0 && display.view_size.x > 0 &&
         display.view_size.y > 0);
  const auto w = static_cast<float>(intrinsics.width);
  const auto h = static_cast<float>(intrinsics.height);
  const bool quarter = normalized_degrees(display.rotation_degrees) % 180 == 90;
  const float rw = quarter ? h : w;
  const float rh = quarter ? w : h;
  const auto vw = static_cast<float>(display.view_size.x);
  const auto vh = static_cast<float>(display.view_size.y);
  return {rw, rh, std::max(vw / rw, vh / rh)};
}

}  // namespace

glm::mat3 image_to_view(const Intrinsics& intrinsics, const DisplayTransform& display) {
  const Fit f = fit(intrinsics, display);
  const auto vw = static_cast<float>(display.view_size.x);
  const auto vh = static_cast<float>(display.view_size.y);
  return translate2(-0.5f, -0.5f) *
         translate2(0.5f * (vw - f.scale * f.rotated_width),
                    0.5f * (vh - f.scale * f.rotated_height)) *
         scale2(f.scale) *
         rotate_image(display.rotation_degrees, static_cast<float>(intrinsics.width),
                      static_cast<float>(intrinsics.height)) *
         translate2(0.5f, 0.5f);
}

glm::mat3 view_to_image(const Intrinsics& intrinsics, const DisplayTransform& display) {
  return glm::inverse(image_to_view(intrinsics, display));
}

float display_scale(const Intrinsics& intrinsics, const DisplayTransform& display) {
  return fit(intrinsics, display).scale;
}

ImageRect visible_image(const Intrinsics& intrinsics, const DisplayTransform& display) {
  const glm::mat3 to_image = view_to_image(intrinsics, display);
  const auto w = static_cast<float>(intrinsics.width);
  const auto h = static_cast<float>(intrinsics.height);
  const auto vw = static_cast<float>(display.view_size.x);
  const auto vh = static_cast<float>(display.view_size.y);
  // The view's edge corners, back in normalized image coordinates.
  glm::vec2 lo(std::numeric_limits<float>::max());
  glm::vec2 hi(std::numeric_limits<float>::lowest());
  for (const glm::vec2 corner : {glm::vec2(-0.5f, -0.5f), glm::vec2(vw - 0.5f, -0.5f),
                                 glm::vec2(-0.5f, vh - 0.5f), glm::vec2(vw - 0.5f, vh - 0.5f)}) {
    const glm::vec3 p = to_image * glm::vec3(corner, 1.0f);
    const glm::vec2 n((p.x + 0.5f) / w, (p.y + 0.5f) / h);
    lo = glm::min(lo, n);
    hi = glm::max(hi, n);
  }
  return {glm::clamp(lo, 0.0f, 1.0f), glm::clamp(hi, 0.0f, 1.0f)};
}

}  // namespace posable::camera
