#pragma once
// A pose of a skeleton and its forward kinematics. Thread-safe: pure functions over plain data.

#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <scene/model.h>

namespace posable::scene {

/// A joint's transform relative to its parent's frame (model frame for a root).
struct JointTransform {
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 translation{0.0f};
  bool operator==(const JointTransform&) const = default;
};

/// One local transform per joint, in the skeleton's order.
struct Pose {
  std::vector<JointTransform> local;
  bool operator==(const Pose&) const = default;
};

/// The rest pose: identity rotations, translations from parent to child rest positions.
Pose rest_pose(const Skeleton& skeleton);

/// Model-space transform of every joint (parents come before children, as in Skeleton).
/// Precondition: pose.local.size() == skeleton.joints.size().
std::vector<glm::mat4> global_transforms(const Skeleton& skeleton, const Pose& pose);

/// The joint palette: global transform times inverse bind matrix, per joint. This is what
/// linear blend skinning multiplies rest-pose vertices by.
std::vector<glm::mat4> skinning_palette(const Skeleton& skeleton, const Pose& pose);

/// Sets joint `j`'s local transform so that its global transform becomes `global`, given the
/// current globals of all joints (as from global_transforms). Children keep their local
/// transforms, so the subtree follows.
void set_global_transform(const Skeleton& skeleton, Pose& pose,
                          const std::vector<glm::mat4>& globals, int j, const glm::mat4& global);

}  // namespace posable::scene
