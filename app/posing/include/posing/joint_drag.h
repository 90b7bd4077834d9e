#pragma once
// The closed-form math behind the gestures, over plain data. The pose lives in model space
// (scene::Pose); gestures act in world space, where the camera is, through a model-to-world
// transform that must be a similarity (rotation, uniform scale, translation), so that a rigid
// motion in the world is a rigid motion of the model. Thread-safe: pure functions.
//
// Translate: the handle moves in the plane through it that faces the camera (constant depth
// along the view axis) and stays under the finger; holding that depth fixed while the camera
// moves pushes or pulls the handle with the device.
// Rotate: the bone turns about the camera's view axis through its pivot (the parent joint, or the
// joint itself for a root) by the signed angle the finger sweeps on screen around the pivot's
// projection. Positive angles are counter-clockwise on screen, which is counter-clockwise as seen
// by the camera: a right-handed turn about the axis pointing from the scene towards the camera.
// In both, the joint's subtree follows rigidly and nothing else moves.

#include <vector>

#include <glm/glm.hpp>

#include <camera/camera.h>
#include <scene/model.h>
#include <scene/pose.h>

namespace posable::posing {

/// World position of joint `joint` in a pose with model-space `globals`.
glm::vec3 joint_world_position(const std::vector<glm::mat4>& globals,
                               const glm::mat4& model_to_world, int joint);

/// The joint a rotation of `joint` turns about: its parent, or itself for a root.
int rotation_pivot(const scene::Skeleton& skeleton, int joint);

/// Unit world vector along the camera's view axis pointing back towards the camera (the camera's
/// +Z). A positive rotation about it is counter-clockwise as seen by the camera and on screen.
glm::vec3 towards_camera(const camera::Camera& camera);

/// Unit world vector the camera looks along (its -Z).
glm::vec3 view_direction(const camera::Camera& camera);

/// Signed angle in radians, in (-pi, pi], from `from` to `to` as seen around `pivot`, all in view
/// pixels (+y down); positive is counter-clockwise on screen. Zero when either point coincides
/// with the pivot.
float swept_angle(const glm::vec2& pivot, const glm::vec2& from, const glm::vec2& to);

/// Moves joint `joint` so that its world position becomes `world_position`, keeping its
/// orientation; its subtree follows. `globals` are the model-space transforms of `pose`
/// (scene::global_transforms). Only pose.local[joint].translation changes.
/// Preconditions: 0 <= joint < joints, pose and globals match the skeleton.
void translate_joint(const scene::Skeleton& skeleton, const std::vector<glm::mat4>& globals,
                     const glm::mat4& model_to_world, int joint, const glm::vec3& world_position,
                     scene::Pose& pose);

/// Turns joint `joint` and its subtree by `angle` radians about the world axis `world_axis`
/// (unit length) through its pivot (rotation_pivot). `globals` are the model-space transforms of
/// `pose`. The distance from the joint to its pivot is preserved. Only pose.local[joint] changes.
/// Preconditions: as translate_joint.
void rotate_joint(const scene::Skeleton& skeleton, const std::vector<glm::mat4>& globals,
                  const glm::mat4& model_to_world, int joint, const glm::vec3& world_axis,
                  float angle, scene::Pose& pose);

/// The world point a translate drag puts the handle at: under `view_pixel`, at camera depth
/// `depth` (metres along the view axis) of the current camera.
glm::vec3 drag_target(const camera::Camera& camera, const glm::vec2& view_pixel, float depth);

}  // namespace posable::posing
