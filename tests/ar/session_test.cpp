#include <ar/session.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <glm/gtc/quaternion.hpp>

namespace posable::ar {
namespace {

namespace fs = std::filesystem;

fs::path temp_folder(const char* name) {
  fs::path p = fs::temp_directory_path() / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

TEST(Session, DescriptionRoundTripsThroughJson) {
  SessionDescription d;
  d.intrinsics = {612.5f, 611.0f, 321.25f, 238.75f, 640, 480};
  d.distortion = {-0.1, 0.02, 0.001, -0.002, 0.0};
  d.fps = 29.97;
  d.start_time = 12.5;
  d.images = "rgb";
  d.frame_times = "rgb.txt";
  d.poses = "trajectory.txt";
  d.pose_camera_axes = CameraAxes::OpenCv;
  d.pose_world_axes = WorldAxes::ZUp;
  d.max_pose_gap = 0.2;
  Plane p;
  p.id = 3;
  p.center_to_world = glm::mat4(glm::mat4_cast(glm::angleAxis(0.5f, glm::vec3(0, 1, 0))));
  p.center_to_world[3] = glm::vec4(0.1f, -0.2f, 0.3f, 1.0f);
  p.extent = {1.5f, 0.75f};
  d.planes = {p};
  d.light = {true, 0.8f, {1.0f, 0.9f, 0.7f}};

  const fs::path dir = temp_folder("posable_ar_session_json");
  ASSERT_TRUE(write_file_atomic(dir / "session.json", session_json(d)));
  auto r = read_session_description(dir);
  ASSERT_TRUE(r) << r.message();
  const SessionDescription& e = r.value();
  EXPECT_EQ(e.intrinsics.width, 640);
  EXPECT_FLOAT_EQ(e.intrinsics.fx, 612.5f);
  EXPECT_FLOAT_EQ(e.intrinsics.cy, 238.75f);
  EXPECT_DOUBLE_EQ(e.distortion.k1, -0.1);
  EXPECT_DOUBLE_EQ(e.distortion.p2, -0.002);
  EXPECT_DOUBLE_EQ(e.fps, 29.97);
  EXPECT_DOUBLE_EQ(e.start_time, 12.5);
  EXPECT_EQ(e.images, "rgb");
  EXPECT_EQ(e.frame_times, "rgb.txt");
  EXPECT_EQ(e.poses, "trajectory.txt");
  EXPECT_EQ(e.pose_camera_axes, CameraAxes::OpenCv);
  EXPECT_EQ(e.pose_world_axes, WorldAxes::ZUp);
  EXPECT_DOUBLE_EQ(e.max_pose_gap, 0.2);
  ASSERT_EQ(e.planes.size(), 1u);
  EXPECT_EQ(e.planes[0].id, 3);
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(e.planes[0].center_to_world[c][k], p.center_to_world[c][k], 1e-6f);
  }
  EXPECT_FLOAT_EQ(e.planes[0].extent.y, 0.75f);
  EXPECT_TRUE(e.light.valid);
  EXPECT_FLOAT_EQ(e.light.ambient_intensity, 0.8f);
  EXPECT_FLOAT_EQ(e.light.color.z, 0.7f);
  fs::remove_all(dir);
}

TEST(Session, JsonErrorsNameTheFileAndTheField) {
  const fs::path dir = temp_folder("posable_ar_session_errors");
  const std::string base =
      R"({"format": "posable-session", "version": 1, "image": {"width": 64, "height": 48},
          "intrinsics": {"fx": 50, "fy": 50, "cx": 32, "cy": 24},
          "frames": {"video": "v.mp4"}, "poses": {"file": "p.txt"})";
  struct Case {
    std::string json;
    std::string expect;
  };
  const Case cases[] = {
      {base + "}", ""},
      {base, "not valid JSON"},
      {"[1, 2]", "top level"},
      {base + R"(, "fps": "fast"})", "\"fps\" must be a number"},
      {base + R"(, "distortion": {"coefficients": [1, 2]}})", "array of 5 numbers"},
      {base + R"(, "conventions": {"world": "z_up"}})", "conventions"},
      {base + R"(, "light": {"ambient_intensity": 1}})", "missing \"color\""},
      {R"({"format": "posable-session", "version": 1, "image": {"width": 64.5, "height": 48}})",
       "whole pixels"},
      {R"({"format": "posable-session", "version": 4294967296})",
       "version 4294967296 is not supported (expected 1)"},
      {R"({"format": "posable-session", "version": 1.5})", "version 1.5 is not supported"},
      {base + R"(, "planes": [{"id": 1e10, "center": [0, 0, 0], "rotation": [0, 0, 0, 1],
                                "extent": [1, 1]}]})",
       "plane: \"id\" must be a whole number"},
      {base + R"(, "planes": [{"id": 2.5, "center": [0, 0, 0], "rotation": [0, 0, 0, 1],
                                "extent": [1, 1]}]})",
       "plane: \"id\" must be a whole number"},
      {base + R"(, "planes": [{"id": -3, "center": [0, 0, 0], "rotation": [0, 0, 0, 1],
                                "extent": [1, 1]}]})",
       ""},
  };
  for (const Case& c : cases) {
    ASSERT_TRUE(write_file_atomic(dir / "session.json", c.json));
    auto r = read_session_description(dir);
    if (c.expect.empty()) {
      EXPECT_TRUE(r) << r.message();
      continue;
    }
    ASSERT_FALSE(r) << c.json;
    EXPECT_NE(r.message().find("session.json"), std::string::npos) << r.message();
    EXPECT_NE(r.message().find(c.expect), std::string::npos) << r.message();
  }
  fs::remove_all(dir);
}

TEST(Session, AtomicWriteLeavesNoTemporaryFiles) {
  const fs::path dir = temp_folder("posable_ar_atomic");
  ASSERT_TRUE(write_file_atomic(dir / "a.txt", "one"));
  ASSERT_TRUE(write_file_atomic(dir / "a.txt", "two"));
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  const Status s = write_file_atomic(dir / "missing_folder" / "a.txt", "x");
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("a.txt"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace posable::ar
