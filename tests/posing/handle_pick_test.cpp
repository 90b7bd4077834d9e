#include <posing/handle_pick.h>
#include <scene/handle_size.h>

#include <gtest/gtest.h>

#include "posing_fixtures.h"

namespace posable::posing {
namespace {

using testing::camera_at;
using testing::Fit;

std::vector<glm::mat4> rest_globals(const scene::Skeleton& s) {
  return scene::global_transforms(s, scene::rest_pose(s));
}

// One joint, drawn 5 px wide at 1 m: its 9 mm target (27 px radius at 6 px/mm) is what a finger
// must hit.
TEST(HandlePick, SmallHandleGetsANineMillimetreTarget) {
  scene::Skeleton s;
  s.joints.push_back({"a", -1, {0.0f, 0.0f, 0.0f}, 0.005f});
  const camera::Camera camera = camera_at({0.0f, 0.0f, 1.0f});
  const auto globals = rest_globals(s);
  const glm::vec2 centre(319.5f, 239.5f);
  EXPECT_NEAR(camera::projected_size(camera, 0.005f, 1.0f), 2.5f, 1e-5f);

  const Pick inside =
      pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(26.5f, 0));
  ASSERT_TRUE(inside.hit());
  EXPECT_EQ(inside.joint, 0);
  EXPECT_NEAR(inside.screen_distance, 26.5f, 1e-3f);
  EXPECT_NEAR(inside.depth, 1.0f, 1e-6f);
  EXPECT_FALSE(
      pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(0, 27.5f)).hit());

  // A denser screen makes the same 9 mm more pixels.
  camera::Camera dense = camera;
  dense.pixels_per_mm = 12.0f;
  EXPECT_TRUE(pick_handle(s, globals, glm::mat4(1.0f), dense, centre + glm::vec2(0, 53.5f)).hit());
  EXPECT_FALSE(pick_handle(s, globals, glm::mat4(1.0f), dense, centre + glm::vec2(0, 54.5f)).hit());
}

// A broad finger (its contact radius from the phone) reaches as far as its contact, but no
// farther than the width of the 9 mm target (54 px at 6 px/mm), however broad it says it is.
TEST(HandlePick, ABroadFingerReachesAsFarAsItsContact) {
  scene::Skeleton s;
  s.joints.push_back({"a", -1, {0.0f, 0.0f, 0.0f}, 0.005f});
  const camera::Camera camera = camera_at({0.0f, 0.0f, 1.0f});
  const auto globals = rest_globals(s);
  const glm::vec2 centre(319.5f, 239.5f);
  PickOptions broad;
  broad.touch_radius = 40.0f;
  EXPECT_FALSE(
      pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(39.5f, 0)).hit());
  EXPECT_TRUE(
      pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(39.5f, 0), broad).hit());
  EXPECT_FALSE(
      pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(40.5f, 0), broad).hit());
  PickOptions palm;
  palm.touch_radius = 300.0f;
  EXPECT_TRUE(
      pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(53.5f, 0), palm).hit());
  EXPECT_FALSE(
      pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(54.5f, 0), palm).hit());
  PickOptions fingertip;  // a contact smaller than the target changes nothing
  fingertip.touch_radius = 10.0f;
  EXPECT_TRUE(
      pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(26.5f, 0), fingertip)
          .hit());
}

TEST(HandlePick, LargeHandleIsHitWhereverItIsDrawn) {
  scene::Skeleton s;
  // A sphere of 0.1 (drawn at 0.6 of it, scene/handle_size.h: 30 px at 1 m), in a skeleton long
  // enough that the size cap leaves it alone.
  s.joints.push_back({"a", -1, {0.0f, 0.0f, 0.0f}, 0.1f});
  s.joints.push_back({"far", 0, {10.0f, 0.0f, 0.0f}, 0.1f});
  ASSERT_FLOAT_EQ(scene::handle_radii(s)[0], 0.06f);
  const camera::Camera camera = camera_at({0.0f, 0.0f, 1.0f});
  const auto globals = rest_globals(s);
  const glm::vec2 centre(319.5f, 239.5f);
  EXPECT_TRUE(pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(29.5f, 0)).hit());
  EXPECT_FALSE(
      pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(30.5f, 0)).hit());
  // Half the model's scale draws it at 15 px: the 9 mm touch target (27 px) governs then.
  const glm::mat4 half = glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
  EXPECT_TRUE(pick_handle(s, globals, half, camera, centre + glm::vec2(26.5f, 0)).hit());
  EXPECT_FALSE(pick_handle(s, globals, half, camera, centre + glm::vec2(27.5f, 0)).hit());
}

TEST(HandlePick, OverlapsResolveByScreenDistanceThenDepth) {
  scene::Skeleton s;
  s.joints.push_back({"front", -1, {0.0f, 0.0f, 0.0f}, 0.005f});
  s.joints.push_back({"behind", -1, {0.0f, 0.0f, -0.5f}, 0.005f});  // same pixel, further
  s.joints.push_back({"beside", -1, {0.03f, 0.0f, 0.0f}, 0.005f});  // 15 px to the right
  const camera::Camera camera = camera_at({0.0f, 0.0f, 1.0f});
  const auto globals = rest_globals(s);
  const glm::vec2 centre(319.5f, 239.5f);

  // On the shared pixel of front and behind: the nearer one.
  EXPECT_EQ(pick_handle(s, globals, glm::mat4(1.0f), camera, centre).joint, 0);
  // Closer on screen to "beside" than to the other two: beside, though all three are in reach.
  EXPECT_EQ(pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(9.0f, 0)).joint, 2);
  // Closer on screen to the pair: the nearer of the pair.
  EXPECT_EQ(pick_handle(s, globals, glm::mat4(1.0f), camera, centre + glm::vec2(6.0f, 0)).joint, 0);
  // Without the front one, the one behind is found along the same ray.
  scene::Skeleton two = s;
  two.joints.erase(two.joints.begin());
  EXPECT_EQ(pick_handle(two, rest_globals(two), glm::mat4(1.0f), camera, centre).joint, 0);
}

TEST(HandlePick, IgnoresHandlesBehindTheCameraAndMismatchedInput) {
  scene::Skeleton s;
  s.joints.push_back({"behind", -1, {0.0f, 0.0f, 2.0f}, 0.005f});
  const camera::Camera camera = camera_at({0.0f, 0.0f, 1.0f});
  EXPECT_FALSE(pick_handle(s, rest_globals(s), glm::mat4(1.0f), camera, {319.5f, 239.5f}).hit());
  EXPECT_FALSE(pick_handle(s, {}, glm::mat4(1.0f), camera, {319.5f, 239.5f}).hit());
  camera::Camera no_view = camera;
  no_view.display.view_size = {0, 0};
  s.joints[0].rest_position.z = 0.0f;
  EXPECT_FALSE(pick_handle(s, rest_globals(s), glm::mat4(1.0f), no_view, {319.5f, 239.5f}).hit());
}

// Aspect fill scales the image up, and a portrait view turns it: the target stays 9 mm in view
// pixels, and the drawn radius follows the fill scale.
TEST(HandlePick, RotatedAndCroppedViews) {
  scene::Skeleton s;
  s.joints.push_back({"a", -1, {0.05f, 0.02f, 0.0f}, 0.005f});
  for (const Fit fit : {Fit::Crop, Fit::Portrait}) {
    const camera::Camera camera = camera_at({0.0f, 0.0f, 1.0f}, fit);
    const auto globals = rest_globals(s);
    const glm::vec2 at(camera::project_to_view(camera, s.joints[0].rest_position));
    EXPECT_TRUE(pick_handle(s, globals, glm::mat4(1.0f), camera, at + glm::vec2(0, 26.5f)).hit());
    EXPECT_FALSE(pick_handle(s, globals, glm::mat4(1.0f), camera, at + glm::vec2(27.5f, 0)).hit());
  }
}

}  // namespace
}  // namespace posable::posing
