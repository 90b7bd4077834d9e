#include <ar/conventions.h>
#include <ar/marker_source.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/videoio.hpp>

#include "session_generator.h"

namespace posable::ar {
namespace {

namespace fs = std::filesystem;

double angle_between(const glm::dmat4& a, const glm::dmat4& b) {
  return glm::degrees(2.0 *
                      std::acos(std::min(1.0, std::abs(glm::dot(rotation_of(a), rotation_of(b))))));
}

MarkerOptions options_for(const fs::path& calibration, const fs::path& board, int dictionary) {
  auto c = read_calibration(calibration);
  auto b = read_marker_board(board, dictionary);
  EXPECT_TRUE(c) << c.message();
  EXPECT_TRUE(b) << b.message();
  MarkerOptions o;
  if (c) o.calibration = c.value();
  if (b) o.board = b.value();
  return o;
}

struct Accuracy {
  int frames = 0;
  int normal = 0;
  double worst_position = 0.0;  // fraction of the camera's distance
  double worst_angle = 0.0;     // degrees
};

Accuracy track_generated(bool smoothing) {
  const auto& g = testing::shared_generated_session();
  MarkerOptions o =
      options_for(g.folder / "calibration.yml", g.folder / "board.yml", g.board.dictionary);
  o.smoothing = smoothing;
  auto source = MarkerSource::open_video(g.folder / "video.avi", o);
  EXPECT_TRUE(source) << source.message();
  Accuracy a;
  if (!source) return a;
  CameraFrame frame;
  for (Update u = source.value()->update(frame); u.status != FrameStatus::Ended;
       u = source.value()->update(frame)) {
    EXPECT_EQ(u.status, FrameStatus::NewFrame) << u.message;
    const TimedPose& truth = g.poses[static_cast<std::size_t>(frame.index)];
    ++a.frames;
    if (frame.tracking.state != TrackingState::Normal) continue;
    ++a.normal;
    const glm::dvec3 p = translation_of(truth.camera_to_world);
    const double error =
        glm::length(translation_of(glm::dmat4(frame.camera_to_world)) - p) / glm::length(p);
    a.worst_position = std::max(a.worst_position, error);
    a.worst_angle = std::max(
        a.worst_angle, angle_between(glm::dmat4(frame.camera_to_world), truth.camera_to_world));
  }
  return a;
}

TEST(Marker, RecoversTheGeneratedPoses) {
  for (const bool smoothing : {false, true}) {
    const Accuracy a = track_generated(smoothing);
    std::printf(
        "  smoothing %s: %d/%d frames normal, worst position %.3f%% of distance, worst "
        "angle %.3f deg\n",
        smoothing ? "on " : "off", a.normal, a.frames, 100.0 * a.worst_position, a.worst_angle);
    EXPECT_EQ(a.frames, 120);
    EXPECT_EQ(a.normal, a.frames);
    EXPECT_LT(a.worst_position, 0.01);
    EXPECT_LT(a.worst_angle, 1.0);
  }
}

TEST(Marker, TracksTheRealVideoContinuously) {
  const fs::path dir = fs::path(POSABLE_TEST_DATA) / "sessions" / "aruco_chessboard";
  MarkerOptions o = options_for(dir / "intrinsics.yml", dir / "chessboardinfo_meters.yml",
                                dictionary_from_name("DICT_ARUCO_ORIGINAL"));
  auto source = MarkerSource::open_video(dir / "chessboard.avi", o);
  ASSERT_TRUE(source) << source.message();
  CameraFrame frame;
  int frames = 0;
  int tracked = 0;
  double worst_step = 0.0;
  double worst_turn = 0.0;
  bool have_previous = false;
  glm::dmat4 previous(1.0);
  for (Update u = source.value()->update(frame); u.status != FrameStatus::Ended;
       u = source.value()->update(frame)) {
    ASSERT_EQ(u.status, FrameStatus::NewFrame) << u.message;
    ++frames;
    const bool measured = frame.tracking.state == TrackingState::Normal;
    if (!measured) {
      std::printf("  frame %lld: %s (%s), %d markers, %.2f px\n",
                  static_cast<long long>(frame.index), to_string(frame.tracking.state),
                  to_string(frame.tracking.reason), source.value()->last_marker_count(),
                  source.value()->last_reprojection_error());
      have_previous = false;
      continue;
    }
    ++tracked;
    const glm::dmat4 pose(frame.camera_to_world);
    // The camera is above the board (world +Y up) and looks down at it.
    EXPECT_GT(pose[3].y, 0.05);
    EXPECT_GT(pose[2].y, 0.0);  // the view direction, -Z, points down
    if (have_previous) {
      worst_step =
          std::max(worst_step, glm::length(translation_of(pose) - translation_of(previous)));
      worst_turn = std::max(worst_turn, angle_between(pose, previous));
    }
    previous = pose;
    have_previous = true;
  }
  std::printf("  %d/%d frames tracked, largest step between frames %.1f mm and %.2f deg\n", tracked,
              frames, 1000.0 * worst_step, worst_turn);
  EXPECT_EQ(frames, 149);
  EXPECT_GE(tracked, static_cast<int>(std::ceil(0.95 * frames)));
  // A hand-held camera at 30 fps: no jumps of centimetres or degrees between frames.
  EXPECT_LT(worst_step, 0.02);
  EXPECT_LT(worst_turn, 3.0);
}

TEST(Marker, LosesAndRegainsTrackingWhenTheBoardLeavesTheView) {
  // 10 frames of the board, 45 frames of bare table, then the board again.
  const auto& g = testing::shared_generated_session();
  testing::GeneratorOptions bare;
  bare.with_board = false;
  bare.frames = 45;
  auto table =
      testing::generate_session(testing::fresh_temp_folder("bare"),
                                fs::path(POSABLE_TEST_DATA) / "wood_table_worn_diff_1k.jpg", bare);
  ASSERT_TRUE(table) << table.message();
  const fs::path video = testing::fresh_temp_folder("loss") / "loss.avi";
  {
    cv::VideoWriter out(video.string(), cv::CAP_OPENCV_MJPEG,
                        cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0, cv::Size(640, 480));
    out.set(cv::VIDEOWRITER_PROP_QUALITY, 95);
    cv::VideoCapture with_board((g.folder / "video.avi").string());
    cv::VideoCapture without((table.value().folder / "video.avi").string());
    cv::Mat f;
    for (int i = 0; i < 10 && with_board.read(f); ++i) out.write(f);
    while (without.read(f)) out.write(f);
    for (int i = 0; i < 10 && with_board.read(f); ++i) out.write(f);
  }
  MarkerOptions o =
      options_for(g.folder / "calibration.yml", g.folder / "board.yml", g.board.dictionary);
  auto source = MarkerSource::open_video(video, o);
  ASSERT_TRUE(source) << source.message();
  CameraFrame frame;
  std::vector<Tracking> states;
  glm::mat4 last_seen(1.0f);
  while (source.value()->update(frame).status == FrameStatus::NewFrame) {
    states.push_back(frame.tracking);
    if (frame.index == 9) last_seen = frame.camera_to_world;
    if (frame.index == 20) {
      EXPECT_EQ(frame.camera_to_world, last_seen);  // held while relocalizing
    }
  }
  ASSERT_EQ(states.size(), 65u);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(states[i].state, TrackingState::Normal) << i;
  for (std::size_t i = 10; i < 40; ++i) {
    EXPECT_EQ(states[i].state, TrackingState::Limited) << i;
    EXPECT_EQ(states[i].reason, TrackingReason::Relocalizing) << i;
  }
  for (std::size_t i = 41; i < 55; ++i)
    EXPECT_EQ(states[i].state, TrackingState::NotAvailable) << i;
  for (std::size_t i = 55; i < 65; ++i) EXPECT_EQ(states[i].state, TrackingState::Normal) << i;
}

TEST(Marker, BadFilesGiveClearErrors) {
  const fs::path bad = fs::path(POSABLE_TEST_DATA) / "bad" / "sessions" / "marker_files";
  const auto missing = read_calibration(bad / "no_such_file.yml");
  EXPECT_FALSE(missing);
  EXPECT_NE(missing.message().find("no_such_file.yml"), std::string::npos);
  for (const char* name :
       {"calibration_garbage.yml", "calibration_no_matrix.yml", "calibration_zero_focal.yml"}) {
    const auto r = read_calibration(bad / name);
    EXPECT_FALSE(r) << name;
    EXPECT_NE(r.message().find(name), std::string::npos) << r.message();
  }
  for (const char* name :
       {"board_pixels.yml", "board_three_corners.yml", "calibration_garbage.yml"}) {
    const auto r = read_marker_board(bad / name, 16);
    EXPECT_FALSE(r) << name;
    EXPECT_NE(r.message().find(name), std::string::npos) << r.message();
  }
  // A calibration for another image size than the video's.
  const auto& g = testing::shared_generated_session();
  MarkerOptions o =
      options_for(g.folder / "calibration.yml", g.folder / "board.yml", g.board.dictionary);
  o.calibration.intrinsics.width = 1280;
  const auto wrong = MarkerSource::open_video(g.folder / "video.avi", o);
  EXPECT_FALSE(wrong);
  EXPECT_NE(wrong.message().find("1280"), std::string::npos) << wrong.message();
  const auto no_video = MarkerSource::open_video(bad / "missing.avi", o);
  EXPECT_FALSE(no_video);
  EXPECT_NE(no_video.message().find("missing.avi"), std::string::npos);
}

}  // namespace
}  // namespace posable::ar

namespace posable::ar {
namespace {

TEST(Marker, RecoversPosesInLargeFramesSearchedAtHalfSize) {
  testing::GeneratorOptions o;
  o.width = 1280;
  o.height = 720;
  o.focal = 1000.0f;
  o.frames = 45;
  auto g =
      testing::generate_session(testing::fresh_temp_folder("hd"),
                                fs::path(POSABLE_TEST_DATA) / "wood_table_worn_diff_1k.jpg", o);
  ASSERT_TRUE(g) << g.message();
  MarkerOptions mo = options_for(g.value().folder / "calibration.yml",
                                 g.value().folder / "board.yml", g.value().board.dictionary);
  auto source = MarkerSource::open_video(g.value().folder / "video.avi", mo);
  ASSERT_TRUE(source) << source.message();
  CameraFrame frame;
  int normal = 0;
  double worst_position = 0.0;
  double worst_angle = 0.0;
  while (source.value()->update(frame).status == FrameStatus::NewFrame) {
    if (frame.tracking.state != TrackingState::Normal) continue;
    ++normal;
    const glm::dmat4& truth =
        g.value().poses[static_cast<std::size_t>(frame.index)].camera_to_world;
    const glm::dvec3 p = translation_of(truth);
    worst_position = std::max(
        worst_position,
        glm::length(translation_of(glm::dmat4(frame.camera_to_world)) - p) / glm::length(p));
    worst_angle = std::max(worst_angle, angle_between(glm::dmat4(frame.camera_to_world), truth));
  }
  std::printf(
      "  720p: %d/45 frames normal, worst position %.3f%% of distance, worst angle %.3f deg\n",
      normal, 100.0 * worst_position, worst_angle);
  EXPECT_EQ(normal, 45);
  EXPECT_LT(worst_position, 0.01);
  EXPECT_LT(worst_angle, 1.0);
}

}  // namespace
}  // namespace posable::ar
