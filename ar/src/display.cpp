#include <ar/conventions.h>
#include <ar/display.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace posable::ar {
namespace {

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

// Clockwise rotation of an image of size (w, h), on edge coordinates (pixel centre + 0.5).
glm::mat3 rotate_image(int degrees, float w, float h) {
  switch (((degrees % 360) + 360) % 360) {
    case 90:  // (x, y) -> (h - y, x)
      return {glm::vec3(0, 1, 0), glm::vec3(-1, 0, 0), glm::vec3(h, 0, 1)};
    case 180:  // (x, y) -> (w - x, h - y)
      return {glm::vec3(-1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(w, h, 1)};
    case 270:  // (x, y) -> (y, w - x)
      return {glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::vec3(0, w, 1)};
    default:
      assert(degrees % 90 == 0 && "rotation must be a multiple of 90 degrees");
      return glm::mat3(1.0f);
  }
}

}  // namespace

DisplayTransform display_transform(const Intrinsics& intrinsics, glm::ivec2 view_size,
                                   int rotation_degrees) {
  assert(intrinsics.width > 0 && intrinsics.height > 0 && view_size.x > 0 && view_size.y > 0);
  const auto w = static_cast<float>(intrinsics.width);
  const auto h = static_cast<float>(intrinsics.height);
  const bool quarter = ((rotation_degrees % 180) + 180) % 180 == 90;
  const float rw = quarter ? h : w;
  const float rh = quarter ? w : h;
  const auto vw = static_cast<float>(view_size.x);
  const auto vh = static_cast<float>(view_size.y);
  const float s = std::max(vw / rw, vh / rh);

  DisplayTransform d;
  d.view_size = view_size;
  d.rotation_degrees = ((rotation_degrees % 360) + 360) % 360;
  d.image_to_view = translate2(-0.5f, -0.5f) *
                    translate2(0.5f * (vw - s * rw), 0.5f * (vh - s * rh)) * scale2(s) *
                    rotate_image(rotation_degrees, w, h) * translate2(0.5f, 0.5f);
  d.view_to_image = glm::inverse(d.image_to_view);

  // The view's edge corners, back in normalized image coordinates.
  glm::vec2 lo(std::numeric_limits<float>::max());
  glm::vec2 hi(std::numeric_limits<float>::lowest());
  for (const glm::vec2 corner : {glm::vec2(-0.5f, -0.5f), glm::vec2(vw - 0.5f, -0.5f),
                                 glm::vec2(-0.5f, vh - 0.5f), glm::vec2(vw - 0.5f, vh - 0.5f)}) {
    const glm::vec3 p = d.view_to_image * glm::vec3(corner, 1.0f);
    const glm::vec2 n((p.x + 0.5f) / w, (p.y + 0.5f) / h);
    lo = glm::min(lo, n);
    hi = glm::max(hi, n);
  }
  d.crop_min = glm::clamp(lo, 0.0f, 1.0f);
  d.crop_max = glm::clamp(hi, 0.0f, 1.0f);
  return d;
}

std::optional<HitResult> hit_test(const CameraFrame& frame, const DisplayTransform& display,
                                  const glm::vec2& view_pixel) {
  if (!frame.tracking.has_pose() || frame.intrinsics.fx <= 0.0f) return std::nullopt;
  const glm::vec3 image = display.view_to_image * glm::vec3(view_pixel, 1.0f);
  const glm::vec3 dir_camera = unproject(frame.intrinsics, glm::vec2(image) / image.z);
  const glm::vec3 origin(frame.camera_to_world[3]);
  const glm::vec3 dir = glm::normalize(glm::mat3(frame.camera_to_world) * dir_camera);

  std::optional<HitResult> best;
  for (const Plane& plane : frame.planes) {
    const glm::vec3 centre(plane.center_to_world[3]);
    const glm::vec3 normal = glm::normalize(glm::vec3(plane.center_to_world[1]));
    const float denom = glm::dot(normal, dir);
    if (std::abs(denom) < 1e-6f) continue;
    const float t = glm::dot(centre - origin, normal) / denom;
    if (t <= 0.0f) continue;
    const glm::vec3 p = origin + t * dir;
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

}  // namespace posable::ar
