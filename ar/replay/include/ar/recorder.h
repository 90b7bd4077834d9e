#pragma once
// Writes the frames of any PoseSource into the session format: a video (MPEG-4 Part 2 in .mp4 via
// OpenCV's FFmpeg backend, or Motion-JPEG in .avi), poses.txt with a pose for every frame that has
// one, frame times, session.json with the intrinsics, planes and average light. The session folder
// appears atomically: everything is written into a temporary folder beside it, then renamed.

#include <ar/pose_source.h>
#include <ar/result.h>

#include <cstdint>
#include <filesystem>
#include <functional>

namespace posable::ar {

enum class VideoCodec { Mpeg4, Mjpeg };

struct RecordOptions {
  VideoCodec codec = VideoCodec::Mpeg4;
  int jpeg_quality = 90;         // Mjpeg only
  std::int64_t max_frames = -1;  // -1: until the source ends
  double fps = 0.0;              // 0: the source's nominal rate
  /// Called after each recorded frame; return false to stop early (the session is still written).
  std::function<bool(const CameraFrame&)> progress;
};

struct RecordSummary {
  std::int64_t frames = 0;
  std::int64_t frames_with_pose = 0;
};

/// Records `source` until it ends (a live source: until max_frames or progress says stop) into
/// `folder`, replacing an existing session there only once the new one is complete. Stepping is
/// used where the source offers it. Call from the thread that drives the source.
Result<RecordSummary> record_session(PoseSource& source, const std::filesystem::path& folder,
                                     const RecordOptions& options = {});

}  // namespace posable::ar
