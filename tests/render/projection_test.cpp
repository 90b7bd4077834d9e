// Points drawn through the renderer land where OpenCV's projectPoints puts them (same
// intrinsics, same pose), after an aspect-fill crop and rotation written out independently here.

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "render_test_support.h"

namespace posable::render {
namespace {

struct ViewCase {
  glm::ivec2 size;
  int rotation;
};

// Image pixel (centre coordinates) to view pixel: rotate clockwise, then scale to cover the view
// and centre the crop, all in edge coordinates (centre + 0.5).
cv::Point2d image_to_view_independent(cv::Point2d p, int w, int h, const ViewCase& view) {
  double x = p.x + 0.5;
  double y = p.y + 0.5;
  double rw = w;
  double rh = h;
  switch (view.rotation) {
    case 90:
      std::tie(x, y) = std::pair(h - y, x);
      std::swap(rw, rh);
      break;
    case 180:
      std::tie(x, y) = std::pair(w - x, h - y);
      break;
    case 270:
      std::tie(x, y) = std::pair(y, w - x);
      std::swap(rw, rh);
      break;
    default:
      break;
  }
  const double s = std::max(view.size.x / rw, view.size.y / rh);
  x = x * s + 0.5 * (view.size.x - s * rw);
  y = y * s + 0.5 * (view.size.y - s * rh);
  return {x - 0.5, y - 0.5};
}

class Projection : public ::testing::TestWithParam<ViewCase> {};

TEST_P(Projection, HandleCentresMatchOpenCvProjectPoints) {
  const ViewCase view = GetParam();
  testing::Gpu gpu = testing::make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;

  scene::Intrinsics k;
  k.width = 320;
  k.height = 240;
  k.fx = 290.0f;
  k.fy = 305.0f;
  k.cx = 163.3f;
  k.cy = 117.8f;
  const scene::Camera camera = testing::look_at_camera({0.7f, 1.4f, 3.0f}, {0.1f, 0.8f, -0.5f}, k,
                                                       {view.size, view.rotation});
  // World points spread over the image at several depths (OpenCV camera: +Z forward, +Y down).
  std::vector<glm::vec3> world;
  for (double u = 30.0; u < 300.0; u += 52.0) {
    for (double v = 25.0; v < 230.0; v += 41.0) {
      const double depth = 2.0 + std::fmod(u * 0.013 + v * 0.007, 2.0);
      const glm::vec3 cv_camera(static_cast<float>((u - k.cx) / k.fx * depth),
                                static_cast<float>((v - k.cy) / k.fy * depth),
                                static_cast<float>(depth));
      const glm::vec3 gl_camera(cv_camera.x, -cv_camera.y, -cv_camera.z);
      world.emplace_back(camera.camera_to_world * glm::vec4(gl_camera, 1.0f));
    }
  }

  // OpenCV's projection of the world points with the world-to-camera pose in its convention.
  const glm::mat4 world_to_camera = glm::inverse(camera.camera_to_world);
  cv::Matx33d rotation;
  cv::Vec3d translation;
  for (int r = 0; r < 3; ++r) {
    const double flip = r == 0 ? 1.0 : -1.0;  // GL camera axes to OpenCV's (y and z flipped)
    for (int c = 0; c < 3; ++c) rotation(r, c) = flip * world_to_camera[c][r];
    translation[r] = flip * world_to_camera[3][r];
  }
  cv::Vec3d rvec;
  cv::Rodrigues(rotation, rvec);
  const cv::Matx33d camera_matrix(k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0);
  std::vector<cv::Point3d> object;
  for (const glm::vec3& p : world) object.emplace_back(p.x, p.y, p.z);
  std::vector<cv::Point2d> image_points;
  cv::projectPoints(object, rvec, translation, camera_matrix, cv::noArray(), image_points);

  // Each point as a tiny handle (a sphere held at a 4-pixel on-screen radius).
  scene::Model model;
  model.name = "points";
  for (std::size_t i = 0; i < world.size(); ++i) {
    model.skeleton.joints.push_back({std::to_string(i), -1, world[i], 0.0f});
  }
  ASSERT_EQ(gpu.renderer->upload(model), "");
  FrameParams params;
  params.camera = camera;
  params.camera.pixels_per_mm = 1.0f;
  params.handle_min_radius_mm = 4.0f;
  params.clear_color = glm::vec4(0.0f);
  params.draw_model = false;
  params.draw_handles = true;
  std::vector<std::uint8_t> rgba;
  ASSERT_EQ(gpu.renderer->draw_to_image(params, rgba), "");
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");

  int checked = 0;
  double worst = 0.0;
  for (const cv::Point2d& image_point : image_points) {
    const cv::Point2d expected = image_to_view_independent(image_point, k.width, k.height, view);
    const int window = 9;
    if (expected.x < window || expected.y < window || expected.x > view.size.x - 1 - window ||
        expected.y > view.size.y - 1 - window) {
      continue;  // cropped away, or too near the edge to measure
    }
    double sx = 0.0;
    double sy = 0.0;
    double count = 0.0;
    const int x0 = static_cast<int>(std::lround(expected.x));
    const int y0 = static_cast<int>(std::lround(expected.y));
    for (int y = y0 - window; y <= y0 + window; ++y) {
      for (int x = x0 - window; x <= x0 + window; ++x) {
        const std::uint8_t red = rgba[(static_cast<std::size_t>(y) * view.size.x + x) * 4];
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

std::string view_name(const ::testing::TestParamInfo<ViewCase>& param_info) {
  const ViewCase& v = param_info.param;
  return std::to_string(v.size.x) + "x" + std::to_string(v.size.y) + "_rot" +
         std::to_string(v.rotation);
}

INSTANTIATE_TEST_SUITE_P(ViewSizesCropsAndRotations, Projection,
                         ::testing::Values(ViewCase{{320, 240}, 0}, ViewCase{{200, 200}, 0},
                                           ViewCase{{400, 200}, 0}, ViewCase{{180, 320}, 90},
                                           ViewCase{{300, 150}, 180}, ViewCase{{240, 260}, 270}),
                         view_name);

}  // namespace
}  // namespace posable::render
