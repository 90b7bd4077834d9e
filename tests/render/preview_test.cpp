// render_rig_preview: the one call behind `posable-rig --render OUT.png`.

#include <gtest/gtest.h>
#include <render/preview.h>

#include <filesystem>

#include "render_test_support.h"

namespace posable::render {
namespace {

TEST(RigPreview, WritesAPngWithModelAndWeightView) {
  const scene::Model model = testing::make_tube_model();
  const std::string path = ::testing::TempDir() + "posable_rig_preview.png";
  std::filesystem::remove(path);
  ASSERT_EQ(render_rig_preview(model, path, 241, 160), "");
  std::vector<std::uint8_t> rgba;
  int width = 0;
  int height = 0;
  ASSERT_TRUE(testing::read_png(path, rgba, width, height));
  EXPECT_EQ(width, 241);
  EXPECT_EQ(height, 160);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  // The model is framed: both halves differ from the clear colour near their centres.
  auto pixel = [&](int x, int y) {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  };
  const std::uint8_t* corner = pixel(0, 0);
  int left_covered = 0;
  int right_covered = 0;
  for (int y = 40; y < 120; ++y) {
    for (int x = 30; x < 90; ++x) {
      if (std::abs(pixel(x, y)[0] - corner[0]) > 20) ++left_covered;
      if (std::abs(pixel(x + 120, y)[0] - corner[0]) > 20) ++right_covered;
    }
  }
  EXPECT_GT(left_covered, 200);
  EXPECT_GT(right_covered, 200);
}

TEST(RigPreview, ReportsBadInputInsteadOfCrashing) {
  const scene::Model model = testing::make_tube_model();
  EXPECT_NE(render_rig_preview(model, "/nonexistent-folder/x.png", 64, 64).find("nonexistent"),
            std::string::npos);
  EXPECT_NE(render_rig_preview(model, ::testing::TempDir() + "x.png", 0, 64), "");
  EXPECT_NE(render_rig_preview(scene::Model{}, ::testing::TempDir() + "x.png", 64, 64), "");
  scene::Pose wrong;
  PreviewOptions options;
  options.pose = &wrong;
  EXPECT_NE(render_rig_preview(model, ::testing::TempDir() + "x.png", 64, 64, options), "");
}

}  // namespace
}  // namespace posable::render
