#include <ar/conventions.h>
#include <ar/display.h>
#include <gtest/gtest.h>

namespace posable::ar {
namespace {

TEST(Display, AspectFillCropsTheOverflow) {
  // 640x480 image in a 1000x500 view: scaled by 1000/640 to cover, 750 rows tall, 125 cut above
  // and below, so the visible rows are 80..400 of 480.
  const Intrinsics k{500, 500, 319.5f, 239.5f, 640, 480};
  const DisplayTransform d = display_transform(k, {1000, 500}, 0);
  EXPECT_NEAR(d.crop_min.x, 0.0f, 1e-6f);
  EXPECT_NEAR(d.crop_max.x, 1.0f, 1e-6f);
  EXPECT_NEAR(d.crop_min.y, 80.0f / 480.0f, 1e-5f);
  EXPECT_NEAR(d.crop_max.y, 400.0f / 480.0f, 1e-5f);
  const glm::vec3 centre = d.image_to_view * glm::vec3(319.5f, 239.5f, 1.0f);
  EXPECT_NEAR(centre.x, 499.5f, 1e-3f);
  EXPECT_NEAR(centre.y, 249.5f, 1e-3f);
}

TEST(Display, PortraitRotationTurnsTheImageClockwise) {
  // A landscape sensor image shown in a portrait view rotated 90 degrees clockwise: the image's
  // top left corner goes to the view's top right.
  const Intrinsics k{500, 500, 319.5f, 239.5f, 640, 480};
  const DisplayTransform d = display_transform(k, {480, 640}, 90);
  const glm::vec3 top_left = d.image_to_view * glm::vec3(-0.5f, -0.5f, 1.0f);
  EXPECT_NEAR(top_left.x, 479.5f, 1e-3f);
  EXPECT_NEAR(top_left.y, -0.5f, 1e-3f);
  const glm::vec3 bottom_right = d.image_to_view * glm::vec3(639.5f, 479.5f, 1.0f);
  EXPECT_NEAR(bottom_right.x, -0.5f, 1e-3f);
  EXPECT_NEAR(bottom_right.y, 639.5f, 1e-3f);
  EXPECT_NEAR(d.crop_min.x, 0.0f, 1e-6f);
  EXPECT_NEAR(d.crop_max.y, 1.0f, 1e-6f);
  const glm::vec3 back = d.view_to_image * top_left;
  EXPECT_NEAR(back.x, -0.5f, 1e-3f);
  EXPECT_NEAR(back.y, -0.5f, 1e-3f);
}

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
  const DisplayTransform d = display_transform(f.intrinsics, {400, 300}, 0);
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
  const DisplayTransform d = display_transform(f.intrinsics, {400, 300}, 0);
  f.tracking = {TrackingState::NotAvailable, TrackingReason::None};
  EXPECT_FALSE(hit_test(f, d, {199.5f, 149.5f}).has_value());
  f = looking_down(-1.0f);  // under the plane, looking further down
  EXPECT_FALSE(hit_test(f, d, {199.5f, 149.5f}).has_value());
}

}  // namespace
}  // namespace posable::ar
