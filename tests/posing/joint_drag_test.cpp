#include <posing/joint_drag.h>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "posing_fixtures.h"

namespace posable::posing {
namespace {

using testing::camera_at;
using testing::chain_rig;
using testing::radians;

constexpr float half_pi = 1.57079632679f;

TEST(JointDrag, SweptAngleIsCounterClockwiseOnScreen) {
  const glm::vec2 pivot(100.0f, 100.0f);
  // Right of the pivot to above it (smaller y is up on screen): a quarter turn counter-clockwise.
  EXPECT_NEAR(swept_angle(pivot, {110.0f, 100.0f}, {100.0f, 90.0f}), half_pi, 1e-6f);
  EXPECT_NEAR(swept_angle(pivot, {110.0f, 100.0f}, {100.0f, 110.0f}), -half_pi, 1e-6f);
  EXPECT_NEAR(swept_angle(pivot, {110.0f, 100.0f}, {90.0f, 100.0f}), 2.0f * half_pi, 1e-6f);
  EXPECT_EQ(swept_angle(pivot, pivot, {90.0f, 100.0f}), 0.0f);
}

TEST(JointDrag, ViewAxesFollowTheCamera) {
  camera::Camera camera = camera_at({1.0f, 2.0f, 3.0f});
  EXPECT_EQ(towards_camera(camera), glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(view_direction(camera), glm::vec3(0.0f, 0.0f, -1.0f));
  camera.camera_to_world =
      glm::rotate(glm::mat4(1.0f), half_pi, glm::vec3(0.0f, 1.0f, 0.0f)) * camera.camera_to_world;
  const glm::vec3 v = view_direction(camera);
  EXPECT_NEAR(v.x, -1.0f, 1e-6f);
  EXPECT_NEAR(v.z, 0.0f, 1e-6f);
}

TEST(JointDrag, TranslateMovesTheJointAndItsSubtreeRigidly) {
  const scene::Skeleton s = chain_rig();
  scene::Pose pose = scene::rest_pose(s);
  pose.local[1].rotation = glm::angleAxis(0.3f, glm::vec3(0.0f, 0.0f, 1.0f));
  const auto before = scene::global_transforms(s, pose);
  // The model stands 2 m away, turned and doubled in size.
  const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -2.0f)) *
                      glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0.0f, 1.0f, 0.0f)) *
                      glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
  const glm::vec3 target(0.5f, 0.25f, -1.5f);
  const glm::quat rotation = pose.local[1].rotation;
  translate_joint(s, before, m, 1, target, pose);
  EXPECT_EQ(pose.local[1].rotation, rotation);  // untouched bits
  const auto after = scene::global_transforms(s, pose);
  const glm::vec3 moved = joint_world_position(after, m, 1);
  EXPECT_NEAR(glm::distance(moved, target), 0.0f, 1e-5f);
  // Children keep their offsets; the parent stays.
  const glm::vec3 shift = moved - joint_world_position(before, m, 1);
  for (const int j : {2, 3}) {
    EXPECT_NEAR(glm::distance(joint_world_position(after, m, j),
                              joint_world_position(before, m, j) + shift),
                0.0f, 1e-5f);
  }
  EXPECT_EQ(joint_world_position(after, m, 0), joint_world_position(before, m, 0));
}

TEST(JointDrag, RotateTurnsAboutTheParentAndKeepsTheBoneLength) {
  const scene::Skeleton s = chain_rig();
  scene::Pose pose = scene::rest_pose(s);
  const auto before = scene::global_transforms(s, pose);
  const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, 0.0f, -1.0f)) *
                      glm::rotate(glm::mat4(1.0f), -0.4f, glm::vec3(1.0f, 0.0f, 0.0f)) *
                      glm::scale(glm::mat4(1.0f), glm::vec3(1.5f));
  const glm::vec3 axis = glm::normalize(glm::vec3(0.2f, 0.3f, 1.0f));
  const float angle = radians(40.0f);
  rotate_joint(s, before, m, 2, axis, angle, pose);
  const auto after = scene::global_transforms(s, pose);
  const glm::vec3 pivot = joint_world_position(after, m, 1);
  EXPECT_EQ(pivot, joint_world_position(before, m, 1));
  const glm::vec3 from = joint_world_position(before, m, 2) - pivot;
  const glm::vec3 to = joint_world_position(after, m, 2) - pivot;
  EXPECT_NEAR(glm::length(to), glm::length(from), 1e-5f);
  EXPECT_NEAR(glm::distance(to, glm::angleAxis(angle, axis) * from), 0.0f, 1e-5f);

  // A root turns about its own centre, and all of the rig with it.
  scene::Pose root_pose = scene::rest_pose(s);
  rotate_joint(s, before, m, 0, axis, angle, root_pose);
  const auto turned = scene::global_transforms(s, root_pose);
  const glm::vec3 centre = joint_world_position(before, m, 0);
  EXPECT_NEAR(glm::distance(joint_world_position(turned, m, 0), centre), 0.0f, 1e-5f);
  for (const int j : {1, 2, 3}) {
    const glm::vec3 expected =
        centre + glm::angleAxis(angle, axis) * (joint_world_position(before, m, j) - centre);
    EXPECT_NEAR(glm::distance(joint_world_position(turned, m, j), expected), 0.0f, 1e-5f);
  }
}

TEST(JointDrag, DragTargetKeepsTheDepthUnderThePixel) {
  for (const auto fit : {testing::Fit::Identity, testing::Fit::Crop, testing::Fit::Portrait}) {
    const camera::Camera camera = camera_at({0.3f, -0.2f, 1.0f}, fit);
    const glm::vec2 pixel(123.25f, 301.5f);
    const glm::vec3 p = drag_target(camera, pixel, 0.8f);
    const glm::vec3 back = camera::project_to_view(camera, p);
    EXPECT_NEAR(back.x, pixel.x, 1e-3f);
    EXPECT_NEAR(back.y, pixel.y, 1e-3f);
    EXPECT_NEAR(back.z, 0.8f, 1e-6f);
  }
}

}  // namespace
}  // namespace posable::posing
