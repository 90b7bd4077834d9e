// How big handles are drawn: at least the on-screen minimum where they have room, and never so big
// that handles crowded on screen (a small or far model) merge into one blob over it.

#include <gtest/gtest.h>

#include "render_test_support.h"

namespace posable::render {
namespace {

constexpr int width = 320;
constexpr int height = 240;

// A camera 3 m in front of the origin, looking at it; 300 view pixels per metre at unit depth.
camera::Camera front_camera() {
  camera::Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = 300.0f;
  k.fy = 300.0f;
  k.cx = 160.0f;
  k.cy = 120.0f;
  return testing::look_at_camera({0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, k, {{width, height}, 0});
}

// Unrigged points (roots, so no links are drawn between them) along x, `gap_px` apart on screen,
// drawn with a 4-pixel minimum radius; returns the frame.
std::vector<std::uint8_t> draw_row(testing::Gpu& gpu, int count, float gap_px) {
  scene::Model model;
  model.name = "row";
  const float step = gap_px * 3.0f / 300.0f;  // metres at 3 m depth
  for (int i = 0; i < count; ++i) {
    const float x = (static_cast<float>(i) - 0.5f * static_cast<float>(count - 1)) * step;
    model.skeleton.joints.push_back({std::to_string(i), -1, {x, 0.0f, 0.0f}, 0.0f});
  }
  EXPECT_EQ(gpu.renderer->upload(model), "");
  std::vector<std::uint8_t> rgba;
  EXPECT_EQ(gpu.renderer->draw_to_image(testing::handles_only(front_camera(), 4.0f), rgba), "");
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");
  return rgba;
}

bool lit(const std::vector<std::uint8_t>& rgba, float x, float y) {
  const auto xi = static_cast<std::size_t>(x);
  const auto yi = static_cast<std::size_t>(y);
  return rgba[(yi * width + xi) * 4] > 30;
}

TEST(HandleSize, ALoneHandleKeepsTheOnScreenMinimum) {
  testing::Gpu gpu = testing::make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  const std::vector<std::uint8_t> rgba = draw_row(gpu, 2, 100.0f);
  // The handles at x = 110 and 210 (view pixels), each 4 pixels in radius.
  for (const float x : {110.0f, 210.0f}) {
    EXPECT_TRUE(lit(rgba, x, 120.0f));
    EXPECT_TRUE(lit(rgba, x + 2.5f, 120.0f)) << "smaller than the minimum at " << x;
    EXPECT_FALSE(lit(rgba, x + 6.5f, 120.0f)) << "larger than the minimum at " << x;
  }
}

TEST(HandleSize, CrowdedHandlesStayApartOnScreen) {
  testing::Gpu gpu = testing::make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  // Ten handles 6 pixels apart: at the 4-pixel minimum they would touch and overlap.
  const int count = 10;
  const float gap = 6.0f;
  const std::vector<std::uint8_t> rgba = draw_row(gpu, count, gap);
  const float first = 160.0f - 0.5f * static_cast<float>(count - 1) * gap;
  for (int i = 0; i < count; ++i) {
    const float x = first + static_cast<float>(i) * gap;
    EXPECT_TRUE(lit(rgba, x, 120.0f)) << "handle " << i << " not drawn";
    if (i + 1 < count) {
      EXPECT_FALSE(lit(rgba, x + 0.5f * gap, 120.0f))
          << "handles " << i << " and " << i + 1 << " run together";
    }
  }
}

}  // namespace
}  // namespace posable::render
