// The camera image behind the model: aspect-filled with the same crop and rotation as the
// projection, and re-uploaded into the same texture every frame.

#include <gtest/gtest.h>

#include <cmath>

#include "render_test_support.h"

namespace posable::render {
namespace {

struct FitCase {
  glm::ivec2 view;
  int rotation;
};

class Background : public ::testing::TestWithParam<FitCase> {};

TEST_P(Background, EveryViewPixelShowsTheImagePixelThatTheProjectionPutsThere) {
  testing::Gpu gpu = testing::make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  // R encodes the image column and G twice the row: bilinear filtering of a linear ramp is
  // exact, so the colour tells which image position each view pixel sampled.
  const int w = 256;
  const int h = 128;
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = rgba.data() + (static_cast<std::size_t>(y) * w + x) * 4;
      p[0] = static_cast<std::uint8_t>(x);
      p[1] = static_cast<std::uint8_t>(2 * y);
      p[2] = 0;
      p[3] = 255;
    }
  }
  FrameParams params;
  params.camera.intrinsics = {200.0f, 200.0f, 127.5f, 63.5f, w, h};
  params.camera.display = {GetParam().view, GetParam().rotation};
  params.background = ImageView{rgba.data(), w, h, 4};
  params.draw_model = false;
  std::vector<std::uint8_t> out;
  ASSERT_EQ(gpu.renderer->draw_to_image(params, out), "");
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");

  const glm::mat3 view_to_image =
      glm::inverse(camera::image_to_view(params.camera.intrinsics, params.camera.display));
  const glm::ivec2 size = GetParam().view;
  double worst = 0.0;
  for (int y = 2; y < size.y - 2; y += 3) {
    for (int x = 2; x < size.x - 2; x += 3) {
      const glm::vec3 expected = view_to_image * glm::vec3(x, y, 1.0f);
      if (expected.x < 1.0f || expected.y < 1.0f || expected.x > w - 2.0f ||
          expected.y > h - 2.0f) {
        continue;  // clamped at the image border
      }
      const std::uint8_t* p = out.data() + (static_cast<std::size_t>(y) * size.x + x) * 4;
      const double dx = p[0] - expected.x;
      const double dy = p[1] / 2.0 - expected.y;
      worst = std::max(worst, std::hypot(dx, dy));
    }
  }
  EXPECT_LE(worst, 1.0) << "image pixels (8-bit ramps quantise to 1 px)";
}

INSTANTIATE_TEST_SUITE_P(CropsAndRotations, Background,
                         ::testing::Values(FitCase{{256, 128}, 0}, FitCase{{100, 100}, 0},
                                           FitCase{{300, 100}, 0}, FitCase{{90, 160}, 90},
                                           FitCase{{200, 120}, 180}, FitCase{{128, 128}, 270}));

TEST(Background, ANewFrameOfTheSameSizeReplacesTheOld) {
  testing::Gpu gpu = testing::make_gpu(ContextApi::Desktop33);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  FrameParams params;
  params.camera.intrinsics = {50.0f, 50.0f, 15.5f, 11.5f, 32, 24};
  params.camera.display = {{32, 24}, 0};
  params.draw_model = false;
  for (std::uint8_t value : {std::uint8_t{40}, std::uint8_t{200}, std::uint8_t{90}}) {
    const std::vector<std::uint8_t> rgb(32 * 24 * 3, value);
    params.background = ImageView{rgb.data(), 32, 24, 3};
    std::vector<std::uint8_t> out;
    ASSERT_EQ(gpu.renderer->draw_to_image(params, out), "");
    EXPECT_EQ(out[(12 * 32 + 16) * 4], value);
  }
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");
}

TEST(Background, RowsWithPaddingAreRead) {
  testing::Gpu gpu = testing::make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  FrameParams params;
  params.camera.intrinsics = {50.0f, 50.0f, 4.5f, 3.5f, 10, 8};
  params.camera.display = {{10, 8}, 0};
  params.draw_model = false;
  const int stride = 10 * 3 + 6;  // 6 bytes of padding per row, filled with a wrong colour
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(stride) * 8, 255);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 30; ++x) rgb[static_cast<std::size_t>(y * stride + x)] = 20;
  }
  params.background = ImageView{rgb.data(), 10, 8, 3, stride};
  std::vector<std::uint8_t> out;
  ASSERT_EQ(gpu.renderer->draw_to_image(params, out), "");
  for (std::size_t p = 0; p < out.size(); p += 4) ASSERT_EQ(out[p], 20) << "pixel " << p / 4;
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");
}

}  // namespace
}  // namespace posable::render
