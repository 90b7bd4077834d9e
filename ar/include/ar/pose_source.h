#pragma once
// The source of camera frames: a replayed session, a live marker board, ARKit or ARCore.
//
// Threading: a source is driven from one thread, the frame loop (the GL thread on device). Call
// update(), info() and playback() from that thread only. The frames it fills are plain values
// whose image pixels are shared and immutable, so a copy may be handed to any other thread.

#include <ar/frame.h>

#include <string>

namespace posable::ar {

enum class FrameStatus {
  NewFrame,  // `frame` holds a new frame
  Waiting,   // nothing new yet (real-time playback ahead of its clock, camera not ready)
  Ended,     // the stream is over (end of a non-looping replay or video)
  Failed,    // a frame could not be read; see the message. The next update() may succeed.
};

struct Update {
  FrameStatus status = FrameStatus::Waiting;
  std::string message;  // set with Failed: names the file and the problem
};

struct SourceInfo {
  std::string name;               // for the UI: a session folder, a camera, "ARKit"
  camera::Intrinsics intrinsics;  // nominal, of the images the source delivers
  double nominal_fps = 30.0;
  bool live = false;  // a camera rather than a recording
};

/// Seeking and pausing for recorded sources. Times are seconds from the start of the stream.
class Playback {
 public:
  virtual ~Playback() = default;
  Playback() = default;
  Playback(const Playback&) = delete;
  Playback& operator=(const Playback&) = delete;

  [[nodiscard]] virtual double duration() const = 0;
  [[nodiscard]] virtual double position() const = 0;
  /// The next update() delivers the frame at (or just after) `seconds`, clamped to the stream.
  virtual void seek(double seconds) = 0;
  /// Paused real-time playback delivers no new frames; stepping is unaffected.
  virtual void set_paused(bool paused) = 0;
  [[nodiscard]] virtual bool paused() const = 0;
  /// At the end, start over instead of reporting Ended.
  virtual void set_loop(bool loop) = 0;
  /// Real time: update() delivers the frame due by the wall clock (skipping late ones).
  /// Stepping: each update() delivers the next frame.
  virtual void set_real_time(bool real_time) = 0;
};

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  PoseSource() = default;
  PoseSource(const PoseSource&) = delete;
  PoseSource& operator=(const PoseSource&) = delete;

  [[nodiscard]] virtual SourceInfo info() const = 0;

  /// Advances the source; with FrameStatus::NewFrame, `frame` is overwritten with the new frame.
  /// Never throws; never blocks longer than decoding one frame.
  virtual Update update(CameraFrame& frame) = 0;

  /// Playback controls for recorded sources; nullptr for live ones.
  virtual Playback* playback() { return nullptr; }
};

}  // namespace posable::ar
