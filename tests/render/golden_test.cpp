// Golden images of a few scenes, compared with a per-pixel tolerance and a maximum share of
// differing pixels (rasterisation may differ along edges between Mesa versions). Regenerate with
// POSABLE_UPDATE_GOLDEN=1 after an intended visual change, then look at the PNGs before committing.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "golden_scenes.h"

namespace posable::render {
namespace {

constexpr int tolerance = 12;  // per channel, of 255
constexpr double max_bad_fraction = 0.01;

std::string golden_path(const std::string& name) {
  return std::string(POSABLE_TEST_DATA) + "/render/" + name + ".png";
}

bool updating() {
  const char* flag = std::getenv("POSABLE_UPDATE_GOLDEN");
  return flag != nullptr && std::string(flag) == "1";
}

TEST(Golden, ScenesMatchTheirImages) {
  testing::Gpu gpu = testing::make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  for (const testing::GoldenScene& scene : testing::golden_scenes()) {
    SCOPED_TRACE(scene.name);
    std::vector<std::uint8_t> rgba;
    int width = 0;
    int height = 0;
    ASSERT_EQ(scene.draw(*gpu.renderer, rgba, width, height), "");
    if (updating()) {
      ASSERT_EQ(write_png(golden_path(scene.name), rgba, width, height), "");
      continue;
    }
    std::vector<std::uint8_t> golden;
    int golden_width = 0;
    int golden_height = 0;
    ASSERT_TRUE(testing::read_png(golden_path(scene.name), golden, golden_width, golden_height))
        << "missing " << golden_path(scene.name) << " (POSABLE_UPDATE_GOLDEN=1 writes it)";
    ASSERT_EQ(golden_width, width);
    ASSERT_EQ(golden_height, height);
    const testing::ImageDiff diff = testing::compare_images(rgba, golden, tolerance);
    EXPECT_LE(diff.bad_fraction, max_bad_fraction)
        << "max difference " << diff.max_channel_difference;
    if (diff.bad_fraction > max_bad_fraction) {
      write_png(std::string(::testing::TempDir()) + scene.name + "_actual.png", rgba, width,
                height);
    }
  }
}

}  // namespace
}  // namespace posable::render
