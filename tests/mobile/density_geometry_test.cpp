// Pixels per millimetre from what each phone says of its screen, and safe areas.
#include <gtest/gtest.h>
#include <mobile/screen_density.h>
#include <mobile/view_geometry.h>

using namespace posable;
using mobile::AndroidDensity;

TEST(ScreenDensity, AndroidTakesThePhysicalDensityWhenItIsPlausible) {
  // A phone of 416 pixels per inch at the 420 dpi bucket, and with a larger display size setting.
  EXPECT_NEAR(mobile::android_pixels_per_mm({416.0f, 416.0f, 420, 420}), 416.0f / 25.4f, 1e-4f);
  EXPECT_NEAR(mobile::android_pixels_per_mm({416.0f, 416.0f, 560, 420}), 416.0f / 25.4f, 1e-4f);
  EXPECT_NEAR(mobile::android_pixels_per_mm({416.0f, 410.0f, 420, 0}), 413.0f / 25.4f, 1e-4f);
  // Placeholders and nonsense: the factory bucket, then the current one, then 160.
  EXPECT_NEAR(mobile::android_pixels_per_mm({160.0f, 160.0f, 480, 440}), 440.0f / 25.4f, 1e-4f);
  EXPECT_NEAR(mobile::android_pixels_per_mm({0.0f, 0.0f, 480, 0}), 480.0f / 25.4f, 1e-4f);
  EXPECT_NEAR(mobile::android_pixels_per_mm({400.0f, 250.0f, 480, 0}), 480.0f / 25.4f, 1e-4f);
  EXPECT_NEAR(mobile::android_pixels_per_mm({5000.0f, 5000.0f, 0, 0}), 160.0f / 25.4f, 1e-4f);
  EXPECT_NEAR(mobile::android_pixels_per_mm({416.0f, 416.0f, 420, 420}, 0.5f),
              0.5f * 416.0f / 25.4f, 1e-4f);
}

TEST(ScreenDensity, IosUsesPublishedDensitiesAndEstimatesTheRest) {
  EXPECT_EQ(mobile::ios_screen_ppi("iPhone14,5"), 460.0f);  // iPhone 13
  EXPECT_EQ(mobile::ios_screen_ppi("iPhone13,1"), 476.0f);  // iPhone 12 mini
  EXPECT_EQ(mobile::ios_screen_ppi("iPhone10,2"), 401.0f);  // iPhone 8 Plus
  EXPECT_EQ(mobile::ios_screen_ppi("iPad14,1"), 326.0f);    // iPad mini (6th generation)
  EXPECT_EQ(mobile::ios_screen_ppi("iPad13,4"), 264.0f);    // iPad Pro 11-inch
  EXPECT_EQ(mobile::ios_screen_ppi("iPhone99,1"), 0.0f);
  EXPECT_EQ(mobile::ios_screen_ppi("x86_64"), 0.0f);

  // Drawn at the native scale, a known model's pixels are its screen's pixels.
  EXPECT_NEAR(mobile::ios_pixels_per_mm("iPhone14,5", false, 3.0f, 3.0f), 460.0f / 25.4f, 1e-3f);
  // The Plus models draw 3x points downsampled to 2.608 physical pixels per point.
  EXPECT_NEAR(mobile::ios_pixels_per_mm("iPhone10,2", false, 2.608f, 2.608f), 401.0f / 25.4f,
              1e-3f);
  // A layer at 2x on the same screen has fewer pixels per millimetre.
  EXPECT_NEAR(mobile::ios_pixels_per_mm("iPhone14,5", false, 3.0f, 2.0f),
              2.0f / 3.0f * 460.0f / 25.4f, 1e-3f);
  // Unknown models: within 6 % of every iPhone of the same scale in the table.
  const float unknown3x = mobile::ios_pixels_per_mm("iPhone99,1", false, 3.0f, 3.0f);
  for (const float ppi : {458.0f, 460.0f}) EXPECT_NEAR(unknown3x, ppi / 25.4f, 0.06f * ppi / 25.4f);
  EXPECT_NEAR(mobile::ios_pixels_per_mm("iPhone99,1", false, 2.0f, 2.0f), 326.0f / 25.4f, 0.1f);
  EXPECT_NEAR(mobile::ios_pixels_per_mm("iPad99,1", true, 2.0f, 2.0f), 264.0f / 25.4f, 0.1f);
}

TEST(ViewGeometry, SafeAreasFromTheContentRectangleAndFromUikitInsets) {
  const app::SafeArea a = mobile::android_safe_area({1080, 2400}, {0, 120, 1080, 2270});
  EXPECT_EQ(a.top, 120.0f);
  EXPECT_EQ(a.bottom, 130.0f);
  EXPECT_EQ(a.left, 0.0f);
  EXPECT_EQ(a.right, 0.0f);
  const app::SafeArea landscape =
      mobile::android_safe_area({2400, 1080}, {90, 0, 2300, 1080}, 0.5f);
  EXPECT_EQ(landscape.left, 45.0f);
  EXPECT_EQ(landscape.right, 50.0f);
  // Nonsense (empty, inverted, outside) covers nothing past the window.
  const app::SafeArea none = mobile::android_safe_area({1080, 2400}, {0, 0, 0, 0});
  EXPECT_EQ(none.top + none.bottom + none.left + none.right, 0.0f);
  const app::SafeArea outside = mobile::android_safe_area({100, 100}, {-5, -5, 300, 300});
  EXPECT_EQ(outside.top + outside.bottom + outside.left + outside.right, 0.0f);

  const app::SafeArea ios = mobile::ios_safe_area(47, 0, 34, 0, 3.0f);
  EXPECT_EQ(ios.top, 141.0f);
  EXPECT_EQ(ios.bottom, 102.0f);
  EXPECT_EQ(mobile::ios_safe_area(-1, 0, 0, 0, 3.0f).top, 0.0f);
}
