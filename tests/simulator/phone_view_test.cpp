// The simulated phone: the 6.1-inch phone's density and safe areas at its own size, and the same
// phone scaled to a view of any other size, so a desktop window lays out what the phone would.
#include <gtest/gtest.h>

#include <simulator/desktop.h>

namespace posable::simulator {
namespace {

constexpr float phone_pixels_per_mm = 460.0f / 25.4f;

TEST(PhoneView, ThePhonesOwnSizeHasItsDensityAndSafeAreas) {
  const app::FrameInput portrait = phone_input({1170, 2532});
  EXPECT_FLOAT_EQ(portrait.pixels_per_mm, phone_pixels_per_mm);
  EXPECT_FLOAT_EQ(portrait.safe_area.top, 141.0f);     // the notch, at the top
  EXPECT_FLOAT_EQ(portrait.safe_area.bottom, 102.0f);  // the home bar, at the bottom
  const app::FrameInput landscape = phone_input({2532, 1170});
  EXPECT_FLOAT_EQ(landscape.pixels_per_mm, phone_pixels_per_mm);
  EXPECT_FLOAT_EQ(landscape.safe_area.right, 141.0f);
  EXPECT_FLOAT_EQ(landscape.safe_area.left, 141.0f);
}

TEST(PhoneView, AnotherSizeIsThePhoneScaledToIt) {
  const app::FrameInput half = phone_input({585, 1266});
  EXPECT_FLOAT_EQ(half.pixels_per_mm, 0.5f * phone_pixels_per_mm);
  EXPECT_FLOAT_EQ(half.safe_area.top, 70.5f);
  EXPECT_FLOAT_EQ(half.safe_area.bottom, 51.0f);
  // The simulator's default window, 1280 x 720: the phone in landscape at 720 / 1170 of its size.
  const app::FrameInput window = phone_input({1280, 720});
  EXPECT_FLOAT_EQ(window.pixels_per_mm, phone_pixels_per_mm * 720.0f / 1170.0f);
  EXPECT_FLOAT_EQ(window.safe_area.right, 141.0f * 720.0f / 1170.0f);
}

}  // namespace
}  // namespace posable::simulator
