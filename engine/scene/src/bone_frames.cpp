#include <scene/bone_frames.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace posable::scene {
namespace {

// The shortest turn taking +Y onto unit vector `d` (half a turn about X for -Y).
glm::quat from_up(const glm::vec3& d) {
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  const float c = glm::dot(up, d);
  if (c < -1.0f + 1e-6f) return glm::angleAxis(glm::pi<float>(), glm::vec3(1.0f, 0.0f, 0.0f));
  const glm::vec3 axis = glm::cross(up, d);
  // Half-angle form: q = (1 + c, axis) normalized.
  return glm::normalize(glm::quat(1.0f + c, axis.x, axis.y, axis.z));
}

}  // namespace

std::vector<glm::quat> bone_orientations(const Skeleton& skeleton) {
  const std::size_t n = skeleton.joints.size();
  std::vector<glm::vec3> child_sum(n, glm::vec3(0.0f));
  std::vector<int> child_count(n, 0);
  float extent = 0.0f;  // for a scale-free "sits on it"
  for (const Joint& joint : skeleton.joints) {
    extent = std::max(extent, glm::length(joint.rest_position));
    if (joint.parent < 0) continue;
    const auto p = static_cast<std::size_t>(joint.parent);
    child_sum[p] += joint.rest_position;
    ++child_count[p];
  }
  const float tiny = 1e-6f * std::max(extent, 1e-12f);
  std::vector<glm::vec3> direction(n, glm::vec3(0.0f, 1.0f, 0.0f));
  std::vector<glm::quat> out(n);
  for (std::size_t j = 0; j < n; ++j) {  // parents come first
    const Joint& joint = skeleton.joints[j];
    glm::vec3 d(0.0f);
    if (child_count[j] > 0) {
      d = child_sum[j] / static_cast<float>(child_count[j]) - joint.rest_position;
    }
    if (glm::length(d) <= tiny && joint.parent >= 0) {
      const auto parent = static_cast<std::size_t>(joint.parent);
      d = joint.rest_position - skeleton.joints[parent].rest_position;  // a leaf carries on
      if (glm::length(d) <= tiny) d = direction[parent];
    }
    if (glm::length(d) <= tiny) d = glm::vec3(0.0f, 1.0f, 0.0f);
    direction[j] = glm::normalize(d);
    out[j] = from_up(direction[j]);
  }
  return out;
}

}  // namespace posable::scene
