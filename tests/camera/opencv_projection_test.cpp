// camera::project_to_view puts world points where OpenCV's projectPoints and an independently
// written aspect fill and rotation put them, for every kind of display.

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "opencv_reference.h"

namespace posable::camera {
namespace {

class OpenCvProjection : public ::testing::TestWithParam<DisplayTransform> {};

TEST_P(OpenCvProjection, ProjectToViewMatchesProjectPoints) {
  Camera cam;
  cam.intrinsics = {290.0f, 305.0f, 163.3f, 117.8f, 320, 240};
  cam.display = GetParam();
  cam.camera_to_world = glm::inverse(
      glm::lookAt(glm::vec3(0.7f, 1.4f, 3.0f), glm::vec3(0.1f, 0.8f, -0.5f), glm::vec3(0, 1, 0)));
  const std::vector<glm::vec3> world = testing::points_over_image(cam);
  const std::vector<cv::Point2d> image = testing::opencv_image_points(cam, world);
  ASSERT_EQ(image.size(), world.size());
  ASSERT_GE(world.size(), 20u);
  for (std::size_t i = 0; i < world.size(); ++i) {
    const cv::Point2d expected = testing::image_to_view_independent(
        image[i], cam.intrinsics.width, cam.intrinsics.height, cam.display);
    const glm::vec3 got = project_to_view(cam, world[i]);
    EXPECT_NEAR(got.x, expected.x, 2e-3) << i;
    EXPECT_NEAR(got.y, expected.y, 2e-3) << i;
    // Back from the view pixel at that depth is the world point.
    const glm::vec3 back = unproject_from_view(cam, glm::vec2(got), got.z);
    EXPECT_NEAR(glm::length(back - world[i]), 0.0f, 1e-4f) << i;
  }
}

std::string display_name(const ::testing::TestParamInfo<DisplayTransform>& info) {
  const DisplayTransform& d = info.param;
  return std::to_string(d.view_size.x) + "x" + std::to_string(d.view_size.y) + "_rot" +
         std::to_string(d.rotation_degrees);
}

INSTANTIATE_TEST_SUITE_P(ViewSizesCropsAndRotations, OpenCvProjection,
                         ::testing::ValuesIn(testing::reference_displays()), display_name);

}  // namespace
}  // namespace posable::camera
