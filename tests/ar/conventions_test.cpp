#include <ar/conventions.h>
#include <ar/pose_track.h>
#include <ar/session.h>
#include <camera/intrinsics.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <random>

namespace posable::ar {
namespace {

glm::dmat4 random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const glm::dquat q = glm::normalize(glm::dquat(u(rng), u(rng), u(rng), u(rng)));
  return pose_from({u(rng), u(rng) + 1.0, u(rng)}, q);
}

void expect_near(const glm::dmat4& a, const glm::dmat4& b, double tol) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], tol) << "column " << c << " row " << r;
  }
}

TEST(Conventions, OpenCvAndGlCameraAxesRoundTrip) {
  std::mt19937 rng(3);
  for (int i = 0; i < 50; ++i) {
    const glm::dmat4 gl = random_pose(rng);
    expect_near(opencv_to_gl_camera(gl_to_opencv_camera(gl)), gl, 1e-12);
    // A point straight ahead: -Z in GL camera space is +Z in OpenCV camera space.
    const glm::dvec3 ahead = glm::dvec3(gl * glm::dvec4(0, 0, -2, 1));
    const glm::dvec4 in_cv = glm::inverse(gl_to_opencv_camera(gl)) * glm::dvec4(ahead, 1.0);
    EXPECT_NEAR(in_cv.z, 2.0, 1e-9);
    // GL +Y (up in the image) is OpenCV -Y.
    const glm::dvec3 up = glm::dvec3(gl * glm::dvec4(0, 1, -2, 1));
    EXPECT_NEAR((glm::inverse(gl_to_opencv_camera(gl)) * glm::dvec4(up, 1.0)).y, -1.0, 1e-9);
  }
}

TEST(Conventions, OpenCvExtrinsicsGiveTheSamePixels) {
  // An OpenCV world-to-camera (rvec, tvec) projects points as K [R|t] X; the GL pose built from
  // it, with camera::project(), must land on the same pixels.
  const camera::Intrinsics k{600.0f, 610.0f, 322.0f, 236.0f, 640, 480};
  const glm::dvec3 rvec(0.2, -0.3, 0.1);
  const glm::dvec3 tvec(0.05, -0.02, 0.8);
  const glm::dmat4 camera_to_world = pose_from_opencv_extrinsics(rvec, tvec);
  const double angle = glm::length(rvec);
  const glm::dmat3 r = glm::mat3_cast(glm::angleAxis(angle, rvec / angle));
  for (const glm::dvec3 x :
       {glm::dvec3(0, 0, 0), glm::dvec3(0.1, 0.05, 0.0), glm::dvec3(-0.1, 0.07, 0.03)}) {
    const glm::dvec3 c = r * x + tvec;  // OpenCV camera space
    const glm::dvec2 expected(k.fx * c.x / c.z + k.cx, k.fy * c.y / c.z + k.cy);
    const glm::vec3 gl_point(glm::inverse(camera_to_world) * glm::dvec4(x, 1.0));
    const glm::vec2 got = camera::project(k, gl_point);
    EXPECT_NEAR(got.x, expected.x, 1e-3);
    EXPECT_NEAR(got.y, expected.y, 1e-3);
    const glm::vec3 back = camera::unproject(k, got) * -gl_point.z;
    EXPECT_NEAR(glm::length(back - gl_point), 0.0f, 1e-5f);
  }
}

TEST(Conventions, TumTrajectoryConvertsAtTheFileBoundary) {
  // A TUM pose: camera at (1, 2, 3) in a +Z-up world, its optical axis (+Z) along world +X, image
  // down (+Y) along world -Z.
  const glm::dmat3 r(glm::dvec3(0, -1, 0), glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0));
  const glm::dquat q = glm::quat_cast(r);
  const glm::dmat4 s = tum_to_session({1, 2, 3}, q, WorldAxes::ZUp);
  // +Y-up world: (x, y, z) -> (x, z, -y).
  EXPECT_NEAR(glm::length(translation_of(s) - glm::dvec3(1, 3, -2)), 0.0, 1e-12);
  // GL looks down -Z: the view direction is world +X; GL +Y (up) is world +Y.
  EXPECT_NEAR(glm::length(glm::dvec3(-s[2]) - glm::dvec3(1, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(glm::dvec3(s[1]) - glm::dvec3(0, 1, 0)), 0.0, 1e-12);

  glm::dvec3 t;
  glm::dquat q2;
  session_to_tum(s, WorldAxes::ZUp, t, q2);
  EXPECT_NEAR(glm::length(t - glm::dvec3(1, 2, 3)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(glm::dot(q2, q)), 1.0, 1e-12);
}

TEST(Conventions, TumFileRoundTripsThroughTheSessionPoseFile) {
  const auto dir = std::filesystem::temp_directory_path() / "posable_ar_tum_round_trip";
  std::filesystem::create_directories(dir);
  std::mt19937 rng(5);
  std::vector<TimedPose> truth;
  truth.reserve(20);
  for (int i = 0; i < 20; ++i) truth.push_back({0.05 * i + 10.0, random_pose(rng)});
  const std::string tum = pose_file_text(truth, CameraAxes::OpenCv, WorldAxes::ZUp);
  ASSERT_TRUE(write_file_atomic(dir / "groundtruth.txt", tum));
  auto read = read_pose_file(dir / "groundtruth.txt", CameraAxes::OpenCv, WorldAxes::ZUp);
  ASSERT_TRUE(read) << read.message();
  ASSERT_EQ(read.value().size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_NEAR(read.value()[i].timestamp, truth[i].timestamp, 1e-6);
    expect_near(read.value()[i].camera_to_world, truth[i].camera_to_world, 1e-7);
  }
  // Session form (GL axes, +Y up) and back to TUM gives the same numbers.
  ASSERT_TRUE(write_file_atomic(dir / "poses.txt",
                                pose_file_text(read.value(), CameraAxes::Gl, WorldAxes::YUp)));
  auto session = read_pose_file(dir / "poses.txt", CameraAxes::Gl, WorldAxes::YUp);
  ASSERT_TRUE(session) << session.message();
  ASSERT_TRUE(write_file_atomic(
      dir / "back.txt", pose_file_text(session.value(), CameraAxes::OpenCv, WorldAxes::ZUp)));
  auto back = read_pose_file(dir / "back.txt", CameraAxes::OpenCv, WorldAxes::ZUp);
  ASSERT_TRUE(back) << back.message();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    expect_near(back.value()[i].camera_to_world, truth[i].camera_to_world, 1e-7);
  }
  std::filesystem::remove_all(dir);
}

TEST(Slerp, InterpolatesAlongTheShorterArc) {
  const glm::dmat4 a = pose_from({0, 0, 0}, glm::angleAxis(0.0, glm::dvec3(0, 1, 0)));
  const glm::dmat4 b =
      pose_from({2, 0, 0}, glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 1, 0)));
  expect_near(interpolate_pose(a, b, 0.0), a, 1e-12);
  expect_near(interpolate_pose(a, b, 1.0), b, 1e-12);
  const glm::dmat4 mid = interpolate_pose(a, b, 0.5);
  expect_near(mid, pose_from({1, 0, 0}, glm::angleAxis(glm::radians(45.0), glm::dvec3(0, 1, 0))),
              1e-12);
  // From +10 to +350 degrees the short way passes through 0, not 180.
  const glm::dmat4 c =
      pose_from({0, 0, 0}, glm::angleAxis(glm::radians(10.0), glm::dvec3(1, 0, 0)));
  const glm::dmat4 d =
      pose_from({0, 0, 0}, glm::angleAxis(glm::radians(350.0), glm::dvec3(1, 0, 0)));
  expect_near(interpolate_pose(c, d, 0.5), glm::dmat4(1.0), 1e-9);
  // Constant angular speed: a quarter of the way is a quarter of the angle.
  const glm::dmat4 e =
      pose_from({0, 0, 0}, glm::angleAxis(glm::radians(120.0), glm::dvec3(0, 0, 1)));
  const glm::dquat quarter = rotation_of(interpolate_pose(a, e, 0.25));
  EXPECT_NEAR(glm::degrees(glm::angle(quarter)), 30.0, 1e-9);
}

TEST(Slerp, PoseTrackSamplesFrameTimesAndReportsGaps) {
  std::vector<TimedPose> poses;
  poses.reserve(5);
  for (int i = 0; i < 5; ++i) {
    poses.push_back({0.1 * i, pose_from({static_cast<double>(i), 0, 0}, glm::dquat(1, 0, 0, 0))});
  }
  poses.push_back({1.0, pose_from({10, 0, 0}, glm::dquat(1, 0, 0, 0))});  // after a gap
  const PoseTrack track(poses, 0.15);
  EXPECT_NEAR(translation_of(*track.sample(0.2)).x, 2.0, 1e-12);
  EXPECT_NEAR(translation_of(*track.sample(0.25)).x, 2.5, 1e-9);
  EXPECT_NEAR(translation_of(*track.sample(0.20005)).x, 2.0, 1e-12);  // within the tolerance
  EXPECT_FALSE(track.sample(0.7).has_value());                        // in the gap: lost
  EXPECT_TRUE(track.sample(1.0).has_value());
  EXPECT_FALSE(track.sample(-0.1).has_value());
  EXPECT_FALSE(track.sample(1.5).has_value());
}

}  // namespace
}  // namespace posable::ar
