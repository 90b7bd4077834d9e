// Points drawn through the renderer land where OpenCV's projectPoints puts them (same
// intrinsics, same pose), after the independent aspect fill and rotation of
// tests/camera/opencv_reference.h.

#include <gtest/gtest.h>

#include <cmath>

#include "../camera/opencv_reference.h"
#include "render_test_support.h"

namespace posable::render {
namespace {

class Projection : public ::testing::TestWithParam<camera::DisplayTransform> {};

TEST_P(Projection, HandleCentresMatchOpenCvProjectPoints) {
  const camera::DisplayTransform view = GetParam();
  testing::Gpu gpu = testing::make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;

  camera::Intrinsics k;
  k.width = 320;
  k.height = 240;
  k.fx = 290.0f;
  k.fy = 305.0f;
  k.cx = 163.3f;
  k.cy = 117.8f;
  const camera::Camera camera =
      testing::look_at_camera({0.7f, 1.4f, 3.0f}, {0.1f, 0.8f, -0.5f}, k, view);
  // World points spread over the image at several depths, and where OpenCV puts them.
  const std::vector<glm::vec3> world = camera::testing::points_over_image(camera);
  const std::vector<cv::Point2d> image_points = camera::testing::opencv_image_points(camera, world);

  // Each point as a tiny handle (a sphere held at a 4-pixel on-screen radius).
  scene::Model model;
  model.name = "points";
  for (std::size_t i = 0; i < world.size(); ++i) {
    model.skeleton.joints.push_back({std::to_string(i), -1, world[i], 0.0f});
  }
  ASSERT_EQ(gpu.renderer->upload(model), "");
  const FrameParams params = testing::handles_only(camera, 4.0f);
  std::vector<std::uint8_t> rgba;
  ASSERT_EQ(gpu.renderer->draw_to_image(params, rgba), "");
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");

  int checked = 0;
  double worst = 0.0;
  for (const cv::Point2d& image_point : image_points) {
    const cv::Point2d expected =
        camera::testing::image_to_view_independent(image_point, k.width, k.height, view);
    const int window = 9;
    if (expected.x < window || expected.y < window || expected.x > view.view_size.x - 1 - window ||
        expected.y > view.view_size.y - 1 - window) {
      continue;  // cropped away, or too near the edge to measure
    }
    double sx = 0.0;
    double sy = 0.0;
    double count = 0.0;
    const int x0 = static_cast<int>(std::lround(expected.x));
    const int y0 = static_cast<int>(std::lround(expected.y));
    for (int y = y0 - window; y <= y0 + window; ++y) {
      for (int x = x0 - window; x <= x0 + window; ++x) {
        const std::uint8_t red = rgba[(static_cast<std::size_t>(y) * view.view_size.x + x) * 4];
        if (red > 30) {
          sx += x;
          sy += y;
          count += 1.0;
        }
      }
    }
    ASSERT_GT(count, 20.0) << "no handle near (" << expected.x << ", " << expected.y << ")";
    const double dx = sx / count - expected.x;
    const double dy = sy / count - expected.y;
    EXPECT_LE(std::hypot(dx, dy), 0.5) << "at (" << expected.x << ", " << expected.y << ")";
    worst = std::max(worst, std::hypot(dx, dy));
    ++checked;
  }
  EXPECT_GE(checked, 6);
  RecordProperty("max_error_px", std::to_string(worst));
  RecordProperty("points", checked);
}

std::string view_name(const ::testing::TestParamInfo<camera::DisplayTransform>& param_info) {
  const camera::DisplayTransform& v = param_info.param;
  return std::to_string(v.view_size.x) + "x" + std::to_string(v.view_size.y) + "_rot" +
         std::to_string(v.rotation_degrees);
}

INSTANTIATE_TEST_SUITE_P(ViewSizesCropsAndRotations, Projection,
                         ::testing::ValuesIn(camera::testing::reference_displays()), view_name);

}  // namespace
}  // namespace posable::render
