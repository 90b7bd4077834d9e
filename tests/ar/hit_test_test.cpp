// The hit test from a view pixel onto a frame's planes.

#include <ar/hit_test.h>
#include <gtest/gtest.h>

namespace posable::ar {
namespace {

CameraFrame looking_down(float height) {
  CameraFrame f;
  f.intrinsics = {400, 400, 199.5f, 149.5f, 400, 300};
  // Camera above the origin looking straight down (-Y), image up along world -Z.
  f.camera_to_world = glm::mat4(1.0f);
  f.camera_to_world[1] = glm::vec4(0, 0, -1, 0);
  f.camera_to_world[2] = glm::vec4(0, 1, 0, 0);
  f.camera_to_world[3] = glm::vec4(0, height, 0, 1);
  f.tracking = {TrackingState::Normal, TrackingReason::None};
  Plane table;
  table.id = 7;
  table.extent = {1.0f, 0.5f};
  f.planes = {table};
  return f;
}

TEST(HitTest, RayThroughAViewPixelLandsOnThePlane) {
  const CameraFrame f = looking_down(2.0f);
  const camera::DisplayTransform d{{400, 300}, 0};
  const auto centre = hit_test(f, d, {199.5f, 149.5f});
  ASSERT_TRUE(centre.has_value());
  EXPECT_EQ(centre->plane_id, 7);
  EXPECT_NEAR(glm::length(centre->position), 0.0f, 1e-5f);
  EXPECT_NEAR(centre->distance, 2.0f, 1e-5f);
  // 80 px right of centre at 2 m with f = 400 is 0.4 m along +X.
  const auto right = hit_test(f, d, {279.5f, 149.5f});
  ASSERT_TRUE(right.has_value());
  EXPECT_NEAR(right->position.x, 0.4f, 1e-5f);
  EXPECT_NEAR(right->position.z, 0.0f, 1e-5f);
  EXPECT_NEAR(right->hit_to_world[1].y, 1.0f, 1e-6f);
  // 60 px down is 0.3 m along +Z: beyond the plane's 0.25 m half depth.
  EXPECT_FALSE(hit_test(f, d, {199.5f, 209.5f}).has_value());
}

TEST(HitTest, NothingWithoutTrackingOrLookingAway) {
  CameraFrame f = looking_down(2.0f);
  const camera::DisplayTransform d{{400, 300}, 0};
  f.tracking = {TrackingState::NotAvailable, TrackingReason::None};
  EXPECT_FALSE(hit_test(f, d, {199.5f, 149.5f}).has_value());
  f = looking_down(-1.0f);  // under the plane, looking further down
  EXPECT_FALSE(hit_test(f, d, {199.5f, 149.5f}).has_value());
}

TEST(HitTest, NearestPlaneAlongTheRayWins) {
  Plane floor;
  floor.id = 1;
  floor.extent = {4.0f, 4.0f};
  Plane table = floor;
  table.id = 2;
  table.center_to_world[3] = glm::vec4(0.0f, 0.7f, 0.0f, 1.0f);
  const camera::Ray down{{0.1f, 2.0f, 0.2f}, {0.0f, -1.0f, 0.0f}};
  const auto hit = hit_test(std::vector<Plane>{floor, table}, down);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->plane_id, 2);
  EXPECT_NEAR(hit->distance, 1.3f, 1e-5f);
  EXPECT_NEAR(glm::length(hit->position - glm::vec3(0.1f, 0.7f, 0.2f)), 0.0f, 1e-6f);
  const camera::Ray up{{0.1f, 2.0f, 0.2f}, {0.0f, 1.0f, 0.0f}};
  EXPECT_FALSE(hit_test(std::vector<Plane>{floor, table}, up).has_value());
}

}  // namespace
}  // namespace posable::ar
