// The same scenes on a GLES 3.0 context and on a desktop GL 3.3 core context: one shader source,
// one code path, so the images agree up to rounding.

#include <gtest/gtest.h>

#include "golden_scenes.h"

namespace posable::render {
namespace {

TEST(ApiParity, Gles3AndGl33CoreDrawTheSameImages) {
  std::vector<std::vector<std::uint8_t>> gles_images;
  {
    testing::Gpu gles = testing::make_gpu(ContextApi::Gles3);
    ASSERT_TRUE(gles.renderer) << gles.error;
    EXPECT_TRUE(gles.renderer->is_gles());
    for (const testing::GoldenScene& scene : testing::golden_scenes()) {
      std::vector<std::uint8_t> rgba;
      int w = 0;
      int h = 0;
      ASSERT_EQ(scene.draw(*gles.renderer, rgba, w, h), "") << scene.name;
      gles_images.push_back(rgba);
    }
  }
  testing::Gpu desktop = testing::make_gpu(ContextApi::Desktop33);
  ASSERT_TRUE(desktop.renderer) << desktop.error;
  EXPECT_FALSE(desktop.renderer->is_gles());
  const std::vector<testing::GoldenScene> scenes = testing::golden_scenes();
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    SCOPED_TRACE(scenes[i].name);
    std::vector<std::uint8_t> rgba;
    int w = 0;
    int h = 0;
    ASSERT_EQ(scenes[i].draw(*desktop.renderer, rgba, w, h), "");
    const testing::ImageDiff diff = testing::compare_images(rgba, gles_images[i], 3);
    EXPECT_LE(diff.bad_fraction, 0.001) << "max difference " << diff.max_channel_difference;
  }
}

}  // namespace
}  // namespace posable::render
