#include <ar/recorder.h>
#include <ar/replay_source.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "session_generator.h"

namespace posable::ar {
namespace {

namespace fs = std::filesystem;

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(Recorder, RecordingAReplayGivesTheSameSession) {
  const auto& g = testing::shared_generated_session();
  const fs::path parent = testing::fresh_temp_folder("record");
  const fs::path out = parent / "copy";
  for (const VideoCodec codec : {VideoCodec::Mpeg4, VideoCodec::Mjpeg}) {
    auto replay = ReplaySource::open(g.folder, {PixelFormat::Rgb8, true, true});
    ASSERT_TRUE(replay) << replay.message();
    RecordOptions options;
    options.codec = codec;
    auto summary = record_session(*replay.value(), out, options);  // replaces the first copy
    ASSERT_TRUE(summary) << summary.message();
    EXPECT_EQ(summary.value().frames, 120);
    EXPECT_EQ(summary.value().frames_with_pose, 120);
    EXPECT_EQ(entries(parent), 1);  // no temporary or old folders left behind

    auto copy = ReplaySource::open(out, {PixelFormat::Rgba8, false, false});
    ASSERT_TRUE(copy) << copy.message();
    EXPECT_EQ(copy.value()->frame_count(), 120);
    EXPECT_EQ(copy.value()->description().planes.size(), 1u);
    CameraFrame frame;
    int n = 0;
    while (copy.value()->update(frame).status == FrameStatus::NewFrame) {
      const glm::dmat4& truth = g.poses[static_cast<std::size_t>(frame.index)].camera_to_world;
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) ASSERT_NEAR(frame.camera_to_world[c][r], truth[c][r], 1e-5);
      }
      ++n;
    }
    EXPECT_EQ(n, 120);
  }
}

TEST(Recorder, StopsEarlyOnRequestAndFailsCleanly) {
  const auto& g = testing::shared_generated_session();
  const fs::path parent = testing::fresh_temp_folder("record_stop");
  auto replay = ReplaySource::open(g.folder);
  ASSERT_TRUE(replay) << replay.message();
  RecordOptions options;
  options.max_frames = 12;
  auto summary = record_session(*replay.value(), parent / "short", options);
  ASSERT_TRUE(summary) << summary.message();
  EXPECT_EQ(summary.value().frames, 12);

  // Into a path below a plain file: an error naming it, nothing left behind.
  { std::ofstream(parent / "file.txt") << "x"; }
  auto again = ReplaySource::open(g.folder);
  ASSERT_TRUE(again);
  auto failed = record_session(*again.value(), parent / "file.txt" / "session");
  EXPECT_FALSE(failed);
  EXPECT_NE(failed.message().find("file.txt"), std::string::npos) << failed.message();
  EXPECT_EQ(entries(parent), 2);
}

}  // namespace
}  // namespace posable::ar
