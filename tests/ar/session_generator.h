#pragma once
// Test tool: renders a session whose truth is known. A photographed surface is the ground plane
// (world y = 0, centred on the origin), optionally with an ArUco board printed on it; a hand-held
// camera path (a smooth walk around the board, hand shake, a few quick moves) is rendered by
// projecting the ground through each exact pose (homography, supersampled) into a video, and
// written out in the session format with its poses, intrinsics, plane, board and calibration.

#include <ar/marker_source.h>
#include <ar/pose_track.h>
#include <ar/result.h>

#include <filesystem>
#include <vector>

namespace posable::ar::testing {

struct GeneratorOptions {
  int width = 640;
  int height = 480;
  float focal = 600.0f;  // pixels, fx = fy
  double fps = 30.0;
  int frames = 120;
  bool with_board = true;
  bool mjpeg = true;      // Motion-JPEG .avi (quality 95); false: MPEG-4 .mp4
  int supersample = 2;    // render at this multiple, then area-downsample
  double distance = 0.5;  // metres from the board centre, on average
  unsigned seed = 1;
};

struct GeneratedSession {
  std::filesystem::path folder;
  MarkerBoard board;
  Calibration calibration;
  std::vector<TimedPose> poses;  // the exact pose of every frame
  float ground_size = 0.0f;      // metres, the textured square
};

/// The camera-to-world pose (GL axes) of the generated path at `time` seconds.
glm::dmat4 generated_pose(double time, const GeneratorOptions& options);

/// Renders the session into `folder` (created). `ground_photo` is the surface image.
Result<GeneratedSession> generate_session(const std::filesystem::path& folder,
                                          const std::filesystem::path& ground_photo,
                                          const GeneratorOptions& options = {});

}  // namespace posable::ar::testing

namespace posable::ar::testing {

/// The session most tests share: generated once per process into a temporary folder (640x480,
/// 120 frames, board on the table). Aborts the test run if it cannot be made.
const GeneratedSession& shared_generated_session();

/// A temporary folder for one test, emptied first.
std::filesystem::path fresh_temp_folder(const std::string& name);

}  // namespace posable::ar::testing
