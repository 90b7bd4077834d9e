#pragma once
// An independent reference for where world points land in the view: OpenCV's projectPoints for
// the pinhole, and the aspect-fill crop and rotation written out here without camera::'s
// matrices. Shared by the camera tests (math) and the render tests (pixels drawn by the GPU).

#include <camera/camera.h>

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <tuple>
#include <utility>
#include <vector>

namespace posable::camera::testing {

/// Image pixel (centre coordinates) to view pixel: rotate clockwise, then scale to cover the view
/// and centre the crop, all in edge coordinates (centre + 0.5).
inline cv::Point2d image_to_view_independent(cv::Point2d p, int w, int h,
                                             const DisplayTransform& display) {
  double x = p.x + 0.5;
  double y = p.y + 0.5;
  double rw = w;
  double rh = h;
  switch (display.rotation_degrees) {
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
  const glm::ivec2 size = display.view_size;
  const double s = std::max(size.x / rw, size.y / rh);
  x = x * s + 0.5 * (size.x - s * rw);
  y = y * s + 0.5 * (size.y - s * rh);
  return {x - 0.5, y - 0.5};
}

/// World points spread over the camera's image at depths of 2 to 4 m.
inline std::vector<glm::vec3> points_over_image(const Camera& camera) {
  const Intrinsics& k = camera.intrinsics;
  std::vector<glm::vec3> world;
  for (double u = 30.0; u < k.width - 20.0; u += 52.0) {
    for (double v = 25.0; v < k.height - 10.0; v += 41.0) {
      const double depth = 2.0 + std::fmod(u * 0.013 + v * 0.007, 2.0);
      // OpenCV camera axes (+Z forward, +Y down) to GL ones (y and z flipped).
      const glm::vec3 gl_camera(static_cast<float>((u - k.cx) / k.fx * depth),
                                -static_cast<float>((v - k.cy) / k.fy * depth),
                                -static_cast<float>(depth));
      world.emplace_back(camera.camera_to_world * glm::vec4(gl_camera, 1.0f));
    }
  }
  return world;
}

/// OpenCV's projection of world points into image pixels, with the camera's world-to-camera pose
/// in OpenCV's convention.
inline std::vector<cv::Point2d> opencv_image_points(const Camera& camera,
                                                    const std::vector<glm::vec3>& world) {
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
  const Intrinsics& k = camera.intrinsics;
  const cv::Matx33d camera_matrix(k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0);
  std::vector<cv::Point3d> object;
  for (const glm::vec3& p : world) object.emplace_back(p.x, p.y, p.z);
  std::vector<cv::Point2d> image_points;
  cv::projectPoints(object, rvec, translation, camera_matrix, cv::noArray(), image_points);
  return image_points;
}

/// The view sizes, crops and rotations both tests run through.
inline std::vector<DisplayTransform> reference_displays() {
  return {{{320, 240}, 0},  {{200, 200}, 0},   {{400, 200}, 0},
          {{180, 320}, 90}, {{300, 150}, 180}, {{240, 260}, 270}};
}

}  // namespace posable::camera::testing
