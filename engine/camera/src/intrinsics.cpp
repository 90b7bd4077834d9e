#include <camera/intrinsics.h>

namespace posable::camera {

glm::vec2 project(const Intrinsics& k, const glm::vec3& p) {
  const float w = -p.z;
  return {k.fx * p.x / w + k.cx, -k.fy * p.y / w + k.cy};
}

glm::vec3 unproject(const Intrinsics& k, const glm::vec2& pixel) {
  return {(pixel.x - k.cx) / k.fx, -(pixel.y - k.cy) / k.fy, -1.0f};
}

}  // namespace posable::camera
