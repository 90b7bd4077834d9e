#pragma once
// Replays a recorded session (see ar/README.md for the format): frames from a video (OpenCV's
// FFmpeg backend) or an image folder, poses slerp-interpolated to the frame times, planes and
// light from session.json. Lens distortion named in the session is removed from each image, so
// frames are pinhole with the session's intrinsics.

#include <ar/pose_source.h>
#include <ar/result.h>
#include <ar/session.h>

#include <filesystem>
#include <memory>

namespace posable::ar {

struct ReplayOptions {
  PixelFormat format = PixelFormat::Rgba8;  // RGBA8 rows are 4-byte aligned for texture upload
  bool real_time = true;  // false: each update() delivers the next frame (stepping)
  bool loop = false;
};

/// Threading as PoseSource: one thread drives it.
class ReplaySource final : public PoseSource, public Playback {
 public:
  /// Opens a session folder; checks session.json, the frames and the pose file against each other
  /// and fails with a message naming the file and the problem.
  static Result<std::unique_ptr<ReplaySource>> open(const std::filesystem::path& folder,
                                                    const ReplayOptions& options = {});
  ~ReplaySource() override;

  [[nodiscard]] SourceInfo info() const override;
  Update update(CameraFrame& frame) override;
  Playback* playback() override { return this; }

  [[nodiscard]] double duration() const override;
  [[nodiscard]] double position() const override;
  void seek(double seconds) override;
  void set_paused(bool paused) override;
  [[nodiscard]] bool paused() const override;
  void set_loop(bool loop) override;
  void set_real_time(bool real_time) override;

  [[nodiscard]] const SessionDescription& description() const;
  [[nodiscard]] const PoseTrack& poses() const;
  [[nodiscard]] std::int64_t frame_count() const;

  struct Impl;

 private:
  explicit ReplaySource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace posable::ar
