#pragma once
// The recorded-session format (documented in ar/README.md): a folder with session.json, a video
// or an image folder, and a pose file whose lines are `timestamp tx ty tz qx qy qz qw` (the TUM
// layout) in the camera axes and world axes that session.json names. Conversions to the
// project's conventions happen here, at the file boundary. Thread-safe: no shared state.

#include <ar/conventions.h>
#include <ar/frame.h>
#include <ar/pose_track.h>
#include <ar/result.h>
#include <base/atomic_file.h>  // posable::write_file_atomic, which session files are written with

#include <filesystem>
#include <string>
#include <vector>

namespace posable::ar {

enum class CameraAxes { Gl, OpenCv };

/// session.json, parsed and checked. Paths are relative to the session folder.
struct SessionDescription {
  int version = 1;
  camera::Intrinsics intrinsics;  // of the stored images (width, height = image size)
  Distortion distortion;          // of the stored images; replay removes it
  double fps = 30.0;
  double start_time = 0.0;  // timestamp of frame 0 when no frame-time file is given
  std::string video;        // either a video file ...
  std::string images;       // ... or a folder of images, sorted by name
  std::string frame_times;  // optional: one line per frame, `timestamp` or `timestamp filename`
  std::string poses = "poses.txt";
  CameraAxes pose_camera_axes = CameraAxes::Gl;
  WorldAxes pose_world_axes = WorldAxes::YUp;
  double max_pose_gap = 0.0;  // seconds; 0 means 1.5 frame intervals
  std::vector<Plane> planes;  // world frame
  LightEstimate light;
};

/// Reads and checks `folder/session.json`.
Result<SessionDescription> read_session_description(const std::filesystem::path& folder);

/// session.json text for a description (the inverse of reading it).
std::string session_json(const SessionDescription& description);

/// Reads a pose file (`timestamp tx ty tz qx qy qz qw` per line, '#' comments) and converts it to
/// camera-to-world poses with GL camera axes in a +Y-up world. Timestamps must increase.
Result<std::vector<TimedPose>> read_pose_file(const std::filesystem::path& file, CameraAxes axes,
                                              WorldAxes world);

/// Pose file text for GL-axes, +Y-up poses, written in the given axes.
std::string pose_file_text(const std::vector<TimedPose>& poses, CameraAxes axes, WorldAxes world);

/// Reads a frame-time file: per line `timestamp` (video) or `timestamp filename` (images, as
/// TUM's rgb.txt). Names are empty where the line has none.
struct FrameTime {
  double timestamp = 0.0;
  std::string name;
};
Result<std::vector<FrameTime>> read_frame_times(const std::filesystem::path& file);

}  // namespace posable::ar
