#include <scene/pose.h>

#include <cassert>

#include <glm/gtc/matrix_transform.hpp>

namespace posable::scene {

Pose rest_pose(const Skeleton& skeleton) {
  Pose pose;
  pose.local.resize(skeleton.joints.size());
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    const glm::vec3 parent_rest =
        joint.parent < 0 ? glm::vec3(0.0f)
                         : skeleton.joints[static_cast<std::size_t>(joint.parent)].rest_position;
    pose.local[j].translation = joint.rest_position - parent_rest;
  }
  return pose;
}

std::vector<glm::mat4> global_transforms(const Skeleton& skeleton, const Pose& pose) {
  assert(pose.local.size() == skeleton.joints.size());
  std::vector<glm::mat4> globals(skeleton.joints.size());
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const JointTransform& t = pose.local[j];
    glm::mat4 local = glm::mat4_cast(t.rotation);
    local[3] = glm::vec4(t.translation, 1.0f);
    const int parent = skeleton.joints[j].parent;
    assert(parent < static_cast<int>(j));
    globals[j] = parent < 0 ? local : globals[static_cast<std::size_t>(parent)] * local;
  }
  return globals;
}

std::vector<glm::mat4> skinning_palette(const Skeleton& skeleton, const Pose& pose) {
  std::vector<glm::mat4> palette = global_transforms(skeleton, pose);
  for (std::size_t j = 0; j < palette.size(); ++j) {
    palette[j] = glm::translate(palette[j], -skeleton.joints[j].rest_position);
  }
  return palette;
}

void set_global_transform(const Skeleton& skeleton, Pose& pose,
                          const std::vector<glm::mat4>& globals, int j, const glm::mat4& global) {
  const auto index = static_cast<std::size_t>(j);
  const int parent = skeleton.joints[index].parent;
  const glm::mat4 local =
      parent < 0 ? global : glm::inverse(globals[static_cast<std::size_t>(parent)]) * global;
  pose.local[index].rotation = glm::normalize(glm::quat_cast(glm::mat3(local)));
  pose.local[index].translation = glm::vec3(local[3]);
}

}  // namespace posable::scene
