#include <ar/marker_source.h>
#include <ar/replay_source.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <thread>

#include "session_generator.h"

namespace posable::ar {
namespace {

namespace fs = std::filesystem;
using testing::fresh_temp_folder;
using testing::shared_generated_session;

double pose_error(const glm::mat4& a, const glm::dmat4& b) {
  double e = 0.0;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) e = std::max(e, std::abs(static_cast<double>(a[c][r]) - b[c][r]));
  }
  return e;
}

std::unique_ptr<ReplaySource> open_stepping(const fs::path& folder) {
  auto r = ReplaySource::open(folder, {PixelFormat::Rgba8, false, false});
  EXPECT_TRUE(r) << r.message();
  return r ? std::move(r.value()) : nullptr;
}

TEST(Replay, SteppingDeliversEveryFrameWithItsRecordedPose) {
  const auto& g = shared_generated_session();
  auto source = open_stepping(g.folder);
  ASSERT_TRUE(source);
  EXPECT_EQ(source->frame_count(), static_cast<std::int64_t>(g.poses.size()));
  CameraFrame frame;
  std::size_t n = 0;
  for (Update u = source->update(frame); u.status != FrameStatus::Ended;
       u = source->update(frame)) {
    ASSERT_EQ(u.status, FrameStatus::NewFrame) << u.message;
    ASSERT_LT(n, g.poses.size());
    EXPECT_EQ(frame.index, static_cast<std::int64_t>(n));
    EXPECT_NEAR(frame.timestamp, g.poses[n].timestamp, 1e-9);
    EXPECT_EQ(frame.tracking.state, TrackingState::Normal);
    EXPECT_LT(pose_error(frame.camera_to_world, g.poses[n].camera_to_world), 1e-5);
    EXPECT_EQ(frame.image.width, 640);
    EXPECT_EQ(frame.image.height, 480);
    EXPECT_EQ(frame.image.format, PixelFormat::Rgba8);
    EXPECT_EQ(frame.image.stride, 640 * 4);
    EXPECT_EQ(frame.image.pixels->size(), 640u * 480u * 4u);
    EXPECT_FLOAT_EQ(frame.intrinsics.fx, g.calibration.intrinsics.fx);
    ASSERT_EQ(frame.planes.size(), 1u);
    EXPECT_FLOAT_EQ(frame.planes[0].extent.x, g.ground_size);
    ++n;
  }
  EXPECT_EQ(n, g.poses.size());
}

TEST(Replay, SeekPauseAndLoop) {
  const auto& g = shared_generated_session();
  auto source = open_stepping(g.folder);
  ASSERT_TRUE(source);
  Playback* playback = source->playback();
  ASSERT_NE(playback, nullptr);
  EXPECT_NEAR(playback->duration(), 4.0, 1e-9);
  CameraFrame frame;
  playback->seek(2.0);
  ASSERT_EQ(source->update(frame).status, FrameStatus::NewFrame);
  EXPECT_EQ(frame.index, 60);
  EXPECT_NEAR(playback->position(), 2.0, 1e-9);
  EXPECT_LT(pose_error(frame.camera_to_world, g.poses[60].camera_to_world), 1e-5);
  playback->seek(0.5);  // backwards
  ASSERT_EQ(source->update(frame).status, FrameStatus::NewFrame);
  EXPECT_EQ(frame.index, 15);
  EXPECT_LT(pose_error(frame.camera_to_world, g.poses[15].camera_to_world), 1e-5);

  playback->seek(100.0);  // clamped to the last frame
  ASSERT_EQ(source->update(frame).status, FrameStatus::NewFrame);
  EXPECT_EQ(frame.index, 119);
  EXPECT_EQ(source->update(frame).status, FrameStatus::Ended);
  playback->set_loop(true);
  ASSERT_EQ(source->update(frame).status, FrameStatus::NewFrame);
  EXPECT_EQ(frame.index, 0);

  // Real time, paused: nothing new however long it waits.
  playback->set_real_time(true);
  playback->set_paused(true);
  EXPECT_TRUE(playback->paused());
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  EXPECT_EQ(source->update(frame).status, FrameStatus::Waiting);
  playback->set_paused(false);
  ASSERT_EQ(source->update(frame).status, FrameStatus::NewFrame);
  EXPECT_EQ(frame.index, 1);
}

TEST(Replay, RealTimePlaybackFollowsTheClock) {
  const auto& g = shared_generated_session();
  auto r = ReplaySource::open(g.folder, {PixelFormat::Rgb8, true, false});
  ASSERT_TRUE(r) << r.message();
  auto& source = *r.value();
  CameraFrame frame;
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(source.update(frame).status, FrameStatus::NewFrame);
  EXPECT_EQ(frame.index, 0);
  EXPECT_EQ(frame.image.format, PixelFormat::Rgb8);
  const Update second = source.update(frame);  // frame 1 is due 33 ms after the first update
  if (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(30)) {
    EXPECT_EQ(second.status, FrameStatus::Waiting);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  const auto seconds_since_start = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const double before = seconds_since_start();
  ASSERT_EQ(source.update(frame).status, FrameStatus::NewFrame);
  const double after = seconds_since_start();
  // Late frames are skipped: the one delivered is the one due now.
  EXPECT_GE(frame.index, static_cast<std::int64_t>(before * 30.0));
  EXPECT_LE(frame.index, static_cast<std::int64_t>(after * 30.0) + 1);
}

void copy_session(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::copy(from, to, fs::copy_options::recursive);
}

TEST(Replay, FramesWithoutAPoseAreTrackingLost) {
  const auto& g = shared_generated_session();
  const fs::path dir = fresh_temp_folder("lost") / "session";
  copy_session(g.folder, dir);
  // Keep poses of frames 5..29 and 40..119: 0..4 come before tracking, 30..39 are lost.
  std::vector<TimedPose> kept;
  for (std::size_t i = 0; i < g.poses.size(); ++i) {
    if (i >= 5 && (i < 30 || i >= 40)) kept.push_back(g.poses[i]);
  }
  ASSERT_TRUE(
      write_file_atomic(dir / "poses.txt", pose_file_text(kept, CameraAxes::Gl, WorldAxes::YUp)));
  auto source = open_stepping(dir);
  ASSERT_TRUE(source);
  CameraFrame frame;
  for (std::size_t i = 0; i < g.poses.size(); ++i) {
    ASSERT_EQ(source->update(frame).status, FrameStatus::NewFrame);
    if (i < 5) {
      EXPECT_EQ(frame.tracking.state, TrackingState::Limited) << i;
      EXPECT_EQ(frame.tracking.reason, TrackingReason::Initializing) << i;
    } else if (i >= 30 && i < 40) {
      EXPECT_EQ(frame.tracking.state, TrackingState::NotAvailable) << i;
      EXPECT_LT(pose_error(frame.camera_to_world, g.poses[29].camera_to_world), 1e-5) << i;
    } else {
      EXPECT_EQ(frame.tracking.state, TrackingState::Normal) << i;
      EXPECT_LT(pose_error(frame.camera_to_world, g.poses[i].camera_to_world), 1e-5) << i;
    }
  }
}

TEST(Replay, TumTrajectoryBesideAnImageFolderIsInterpolated) {
  // A TUM-style dataset: rgb/ with rgb.txt (timestamp filename), groundtruth.txt at twice the
  // frame rate in OpenCV camera axes and a +Z-up world, offset to a different clock origin.
  const auto& g = shared_generated_session();
  const fs::path dir = fresh_temp_folder("tum");
  fs::create_directories(dir / "rgb");
  cv::VideoCapture video((g.folder / "video.avi").string());
  std::string rgb_list = "# timestamp filename\n";
  const double t0 = 1305031102.0;
  for (int i = 0; i < 10; ++i) {
    cv::Mat bgr;
    ASSERT_TRUE(video.read(bgr));
    const std::string name = std::to_string(i) + ".png";
    ASSERT_TRUE(cv::imwrite((dir / "rgb" / name).string(), bgr));
    char line[64];
    std::snprintf(line, sizeof(line), "%.6f %s\n",
                  t0 + g.poses[static_cast<std::size_t>(i)].timestamp, name.c_str());
    rgb_list += line;
  }
  ASSERT_TRUE(write_file_atomic(dir / "rgb.txt", rgb_list));
  // Ground truth at 60 Hz from the generator's continuous path.
  std::vector<TimedPose> truth;
  for (int i = 0; i < 20; ++i) {
    const double t = i / 60.0;
    truth.push_back({t0 + t, testing::generated_pose(t, {})});
  }
  ASSERT_TRUE(write_file_atomic(dir / "groundtruth.txt",
                                pose_file_text(truth, CameraAxes::OpenCv, WorldAxes::ZUp)));
  SessionDescription d;
  d.intrinsics = g.calibration.intrinsics;
  d.images = "rgb";
  d.frame_times = "rgb.txt";
  std::string json = session_json(d);
  // The TUM form of the poses section, as a person would write it.
  const auto at = json.find("\"poses\"");
  const auto end = json.find('}', at);
  json.replace(at, end - at + 1, R"("poses": {"file": "groundtruth.txt", "format": "tum"})");
  ASSERT_TRUE(write_file_atomic(dir / "session.json", json));

  auto source = open_stepping(dir);
  ASSERT_TRUE(source);
  CameraFrame frame;
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(source->update(frame).status, FrameStatus::NewFrame);
    EXPECT_NEAR(frame.timestamp, t0 + i / 30.0, 1e-6);
    ASSERT_EQ(frame.tracking.state, TrackingState::Normal) << i;
    // Frame times fall on every other ground-truth sample.
    EXPECT_LT(
        pose_error(frame.camera_to_world, g.poses[static_cast<std::size_t>(i)].camera_to_world),
        1e-5);
  }
  EXPECT_EQ(source->update(frame).status, FrameStatus::Ended);
}

// The recipe of ar/README.md on a folder laid out exactly as TUM publishes its RGB-D datasets:
// rgb/ and depth/ with their lists, whose names (`rgb/<time>.png`) are relative to the dataset's
// root, TUM's header comments, ground truth with 4 decimals at its own rate, accelerometer data;
// and the session.json the README gives, copied from the README itself.
std::string readme_tum_session_json() {
  std::ifstream in(POSABLE_SOURCE_DIR "/ar/README.md");
  std::string line;
  std::string json;
  bool in_block = false;
  while (std::getline(in, line)) {
    if (line.find("is therefore a session once this") != std::string::npos) in_block = true;
    if (!in_block) continue;
    if (line.rfind("    ", 0) == 0) {
      json += line.substr(4) + "\n";
    } else if (!json.empty()) {
      break;
    }
  }
  return json;
}

TEST(Replay, TumDatasetAsPublishedReplays) {
  const std::string json = readme_tum_session_json();
  ASSERT_NE(json.find("\"rgb.txt\""), std::string::npos) << "the README's recipe moved:\n" << json;
  const auto& g = shared_generated_session();
  const fs::path dir = fresh_temp_folder("tum_published") / "rgbd_dataset_freiburg1_xyz";
  fs::create_directories(dir / "rgb");
  fs::create_directories(dir / "depth");
  cv::VideoCapture video((g.folder / "video.avi").string());
  const double t0 = 1305031102.175304;
  std::string rgb =
      "# color images\n# file: 'rgbd_dataset_freiburg1_xyz.bag'\n"
      "# timestamp filename\n";
  std::string depth =
      "# depth maps\n# file: 'rgbd_dataset_freiburg1_xyz.bag'\n"
      "# timestamp filename\n";
  std::vector<double> stamps;
  for (int i = 0; i < 8; ++i) {
    cv::Mat bgr;
    ASSERT_TRUE(video.read(bgr));
    cv::Mat frame;
    cv::resize(bgr, frame, cv::Size(640, 480));
    char stamp[32];
    std::snprintf(stamp, sizeof(stamp), "%.6f", t0 + i / 30.0);
    stamps.push_back(std::stod(stamp));
    ASSERT_TRUE(cv::imwrite((dir / "rgb" / (std::string(stamp) + ".png")).string(), frame));
    rgb += std::string(stamp) + " rgb/" + stamp + ".png\n";
    cv::Mat d(480, 640, CV_16UC1, cv::Scalar(5000));
    ASSERT_TRUE(cv::imwrite((dir / "depth" / (std::string(stamp) + ".png")).string(), d));
    depth += std::string(stamp) + " depth/" + stamp + ".png\n";
  }
  ASSERT_TRUE(write_file_atomic(dir / "rgb.txt", rgb));
  ASSERT_TRUE(write_file_atomic(dir / "depth.txt", depth));
  ASSERT_TRUE(write_file_atomic(dir / "accelerometer.txt",
                                "# accelerometer data\n# timestamp ax ay az\n"
                                "1305031102.1758 0.0 -9.8 0.0\n"));
  // Ground truth at 100 Hz, 4 decimals, in TUM's axes (OpenCV camera, +Z-up world).
  std::string truth =
      "# ground truth trajectory\n# file: 'rgbd_dataset_freiburg1_xyz.bag'\n"
      "# timestamp tx ty tz qx qy qz qw\n";
  std::vector<TimedPose> poses;
  for (int i = 0; i < 40; ++i) {
    char stamp[32];
    std::snprintf(stamp, sizeof(stamp), "%.4f", 1305031102.1600 + i * 0.01);
    poses.push_back({std::stod(stamp), testing::generated_pose(std::stod(stamp) - t0, {})});
  }
  const std::string body = pose_file_text(poses, CameraAxes::OpenCv, WorldAxes::ZUp);
  truth += body.substr(body.find('\n') + 1);  // TUM's own header instead of ours
  ASSERT_TRUE(write_file_atomic(dir / "groundtruth.txt", truth));
  ASSERT_TRUE(write_file_atomic(dir / "session.json", json));

  auto source = open_stepping(dir);
  ASSERT_TRUE(source);
  EXPECT_EQ(source->info().intrinsics.width, 640);
  CameraFrame frame;
  for (int i = 0; i < 8; ++i) {
    ASSERT_EQ(source->update(frame).status, FrameStatus::NewFrame) << i;
    EXPECT_NEAR(frame.timestamp, stamps[static_cast<std::size_t>(i)], 1e-6);
    EXPECT_EQ(frame.image.width, 640);
    ASSERT_EQ(frame.tracking.state, TrackingState::Normal) << i;
    // Between ground-truth samples 10 ms apart, the interpolated pose is close to the path.
    const glm::dmat4 expected =
        testing::generated_pose(stamps[static_cast<std::size_t>(i)] - t0, {});
    EXPECT_LT(pose_error(frame.camera_to_world, expected), 2e-3) << i;
  }
  EXPECT_EQ(source->update(frame).status, FrameStatus::Ended);
}

// Names in a frame-time file come from whoever wrote it: none may reach outside the session.
TEST(Replay, FrameTimeNamesStayInsideTheSession) {
  const auto& g = shared_generated_session();
  const fs::path root = fresh_temp_folder("tum_escape");
  const fs::path dir = root / "session";
  fs::create_directories(dir / "rgb");
  cv::VideoCapture video((g.folder / "video.avi").string());
  cv::Mat bgr;
  ASSERT_TRUE(video.read(bgr));
  ASSERT_TRUE(cv::imwrite((root / "outside.png").string(), bgr));
  ASSERT_TRUE(cv::imwrite((dir / "rgb" / "0.png").string(), bgr));
  ASSERT_TRUE(write_file_atomic(
      dir / "poses.txt", pose_file_text({g.poses[0], g.poses[1]}, CameraAxes::Gl, WorldAxes::YUp)));
  SessionDescription d;
  d.intrinsics = g.calibration.intrinsics;
  d.images = "rgb";
  d.frame_times = "rgb.txt";
  ASSERT_TRUE(write_file_atomic(dir / "session.json", session_json(d)));
  for (const std::string& name : {std::string("../outside.png"), std::string("../../outside.png"),
                                  (root / "outside.png").string()}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(write_file_atomic(dir / "rgb.txt", "0.0 " + name + "\n"));
    const auto opened = ReplaySource::open(dir);
    ASSERT_FALSE(opened);
    EXPECT_TRUE(opened.message().find("leaves the session") != std::string::npos ||
                opened.message().find("absolute") != std::string::npos)
        << opened.message();
  }
}

TEST(Replay, DistortedSessionsAreUndistortedOnReplay) {
  // The same frames declared with pincushion distortion come back pinhole: a straight row of the
  // stored image bends, so the replayed image differs near the borders but not at the centre.
  const auto& g = shared_generated_session();
  const fs::path dir = fresh_temp_folder("distorted") / "session";
  copy_session(g.folder, dir);
  auto d = read_session_description(dir);
  ASSERT_TRUE(d) << d.message();
  d.value().distortion = {0.3, 0.1, 0.0, 0.0, 0.0};
  ASSERT_TRUE(write_file_atomic(dir / "session.json", session_json(d.value())));
  auto plain = open_stepping(g.folder);
  auto undistorted = open_stepping(dir);
  ASSERT_TRUE(plain && undistorted);
  CameraFrame a;
  CameraFrame b;
  ASSERT_EQ(plain->update(a).status, FrameStatus::NewFrame);
  ASSERT_EQ(undistorted->update(b).status, FrameStatus::NewFrame);
  auto pixel = [](const CameraFrame& f, int x, int y) {
    return f.image.data() + static_cast<std::ptrdiff_t>(y) * f.image.stride +
           static_cast<std::ptrdiff_t>(x) * 4;
  };
  const int cx = static_cast<int>(std::lround(a.intrinsics.cx));
  const int cy = static_cast<int>(std::lround(a.intrinsics.cy));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(pixel(a, cx, cy)[c], pixel(b, cx, cy)[c], 3);
  // The corners of the pinhole view of a pincushion capture lie outside the capture: black.
  EXPECT_EQ(pixel(b, 0, 0)[0] + pixel(b, 0, 0)[1] + pixel(b, 0, 0)[2], 0);
}

TEST(Replay, MalformedSessionsGiveClearErrors) {
  const fs::path corpus = fs::path(POSABLE_TEST_DATA) / "bad" / "sessions";
  int folders = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name == "marker_files") continue;  // marker_test's
    ++folders;
    std::string error;
    auto r = ReplaySource::open(entry.path(), {PixelFormat::Rgba8, false, false});
    if (!r) {
      error = r.message();
    } else {
      // Opened: playing it through must report the bad frame instead of crashing.
      CameraFrame frame;
      for (int i = 0; i < 100; ++i) {
        const Update u = r.value()->update(frame);
        if (u.status == FrameStatus::Failed) {
          error = u.message;
          break;
        }
        if (u.status == FrameStatus::Ended) break;
      }
    }
    EXPECT_FALSE(error.empty()) << name << " was accepted";
    EXPECT_NE(error.find(name), std::string::npos) << name << ": " << error;
    std::printf("  %-26s %s\n", name.c_str(), error.c_str());
  }
  EXPECT_GE(folders, 25);
}

}  // namespace
}  // namespace posable::ar

namespace posable::ar {
namespace {

TEST(Replay, BundledSessionOverlaysTheBoardOnItsVideo) {
  // The default session's poses put the board's corners where the markers are in its frames.
  const fs::path session = fs::path(POSABLE_ASSETS) / "sessions" / "aruco_chessboard";
  const fs::path original = fs::path(POSABLE_TEST_DATA) / "sessions" / "aruco_chessboard";
  auto board = read_marker_board(original / "chessboardinfo_meters.yml",
                                 dictionary_from_name("DICT_ARUCO_ORIGINAL"));
  ASSERT_TRUE(board) << board.message();
  auto source = open_stepping(session);
  ASSERT_TRUE(source);
  const glm::dmat4 to_world = board_to_world(board.value());
  auto dictionary = cv::aruco::getPredefinedDictionary(board.value().dictionary);
  CameraFrame frame;
  int frames = 0;
  int with_pose = 0;
  std::vector<double> errors;
  while (source->update(frame).status == FrameStatus::NewFrame) {
    ++frames;
    if (frame.tracking.state != TrackingState::Normal) continue;
    ++with_pose;
    if (frame.index % 10 != 0) continue;
    const cv::Mat rgba(frame.image.height, frame.image.width, CV_8UC4,
                       const_cast<std::uint8_t*>(frame.image.data()));
    cv::Mat gray;
    cv::cvtColor(rgba, gray, cv::COLOR_RGBA2GRAY);
    std::vector<int> ids;
    std::vector<std::vector<cv::Point2f>> found;
    auto parameters = cv::aruco::DetectorParameters::create();
    parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    cv::aruco::detectMarkers(gray, dictionary, found, ids, parameters);
    const glm::dmat4 world_to_camera = glm::inverse(glm::dmat4(frame.camera_to_world));
    for (std::size_t m = 0; m < ids.size(); ++m) {
      const auto it = std::find(board.value().ids.begin(), board.value().ids.end(), ids[m]);
      if (it == board.value().ids.end()) continue;
      const auto& corners =
          board.value().corners[static_cast<std::size_t>(it - board.value().ids.begin())];
      for (std::size_t c = 0; c < 4; ++c) {
        const glm::dvec4 world = to_world * glm::dvec4(glm::dvec3(corners[c]), 1.0);
        const glm::vec2 p = camera::project(frame.intrinsics, glm::vec3(world_to_camera * world));
        errors.push_back(std::hypot(found[m][c].x - p.x, found[m][c].y - p.y));
      }
    }
  }
  ASSERT_FALSE(errors.empty());
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  const double p95 = errors[errors.size() * 95 / 100];
  std::printf("  %d/%d frames with a pose; corner overlay error median %.2f px, 95%% %.2f px\n",
              with_pose, frames, median, p95);
  EXPECT_EQ(frames, 149);
  EXPECT_GE(with_pose, 142);
  EXPECT_LT(median, 1.0);
  EXPECT_LT(p95, 3.0);
}

}  // namespace
}  // namespace posable::ar
