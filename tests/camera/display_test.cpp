// The display transform: rotation by multiples of 90 degrees, then aspect fill.

#include <camera/display.h>
#include <gtest/gtest.h>

namespace posable::camera {
namespace {

const Intrinsics vga{500, 500, 319.5f, 239.5f, 640, 480};

TEST(Display, AspectFillCropsTheOverflow) {
  // 640x480 image in a 1000x500 view: scaled by 1000/640 to cover, 750 rows tall, 125 cut above
  // and below, so the visible rows are 80..400 of 480.
  const DisplayTransform d{{1000, 500}, 0};
  const ImageRect crop = visible_image(vga, d);
  EXPECT_NEAR(crop.min.x, 0.0f, 1e-6f);
  EXPECT_NEAR(crop.max.x, 1.0f, 1e-6f);
  EXPECT_NEAR(crop.min.y, 80.0f / 480.0f, 1e-5f);
  EXPECT_NEAR(crop.max.y, 400.0f / 480.0f, 1e-5f);
  const glm::vec3 centre = image_to_view(vga, d) * glm::vec3(319.5f, 239.5f, 1.0f);
  EXPECT_NEAR(centre.x, 499.5f, 1e-3f);
  EXPECT_NEAR(centre.y, 249.5f, 1e-3f);
  EXPECT_NEAR(display_scale(vga, d), 1000.0f / 640.0f, 1e-6f);
}

TEST(Display, PortraitRotationTurnsTheImageClockwise) {
  // A landscape sensor image shown in a portrait view rotated 90 degrees clockwise: the image's
  // top left corner goes to the view's top right.
  const DisplayTransform d{{480, 640}, 90};
  const glm::mat3 to_view = image_to_view(vga, d);
  const glm::vec3 top_left = to_view * glm::vec3(-0.5f, -0.5f, 1.0f);
  EXPECT_NEAR(top_left.x, 479.5f, 1e-3f);
  EXPECT_NEAR(top_left.y, -0.5f, 1e-3f);
  const glm::vec3 bottom_right = to_view * glm::vec3(639.5f, 479.5f, 1.0f);
  EXPECT_NEAR(bottom_right.x, -0.5f, 1e-3f);
  EXPECT_NEAR(bottom_right.y, 639.5f, 1e-3f);
  const ImageRect crop = visible_image(vga, d);
  EXPECT_NEAR(crop.min.x, 0.0f, 1e-6f);
  EXPECT_NEAR(crop.max.y, 1.0f, 1e-6f);
  const glm::vec3 back = view_to_image(vga, d) * top_left;
  EXPECT_NEAR(back.x, -0.5f, 1e-3f);
  EXPECT_NEAR(back.y, -0.5f, 1e-3f);
}

TEST(Display, EveryRotationRoundTripsAndKeepsAUniformScale) {
  for (const int degrees : {0, 90, 180, 270, -90, 450}) {
    const DisplayTransform d{{390, 844}, degrees};
    const glm::mat3 to_view = image_to_view(vga, d);
    const glm::mat3 to_image = view_to_image(vga, d);
    const float s = display_scale(vga, d);
    // The linear part is a rotation by a multiple of 90 degrees times s.
    EXPECT_NEAR(glm::length(glm::vec2(to_view[0])), s, 1e-5f) << degrees;
    EXPECT_NEAR(glm::length(glm::vec2(to_view[1])), s, 1e-5f) << degrees;
    EXPECT_NEAR(glm::dot(glm::vec2(to_view[0]), glm::vec2(to_view[1])), 0.0f, 1e-5f) << degrees;
    for (const glm::vec2 p : {glm::vec2(0.0f), glm::vec2(12.5f, 400.0f), glm::vec2(639.5f, 3.0f)}) {
      const glm::vec3 back = to_image * (to_view * glm::vec3(p, 1.0f));
      EXPECT_NEAR(glm::length(glm::vec2(back) - p), 0.0f, 1e-3f) << degrees;
    }
  }
  // Portrait fills 390x844 from 480x640 (rotated): 844 / 640.
  EXPECT_NEAR(display_scale(vga, {{390, 844}, 90}), 1.31875f, 1e-6f);
  EXPECT_NEAR(display_scale(vga, {{800, 400}, 0}), 1.25f, 1e-6f);
}

}  // namespace
}  // namespace posable::camera
