#pragma once
// Live camera pose from a printed ArUco marker board seen by a webcam or in any video (OpenCV's
// aruco module): markers are detected, the camera pose is solved by PnP against the board's layout
// with the calibration's distortion modelled, then smoothed with an adaptive low-pass (strong when
// still, nearly none when moving, so it removes jitter without visible lag). The board is the
// ground plane; its centre is the world origin and its printed side faces +Y. Delivered images are
// undistorted to the calibration's camera matrix, so frames are pinhole.
//
// Tracking state from detection quality: Normal with two or more markers and a small reprojection
// error; Limited(InsufficientFeatures) with one marker or a large error; Limited(ExcessiveMotion)
// when the camera moved implausibly fast since the last frame; Limited(Initializing) before the
// board was first seen; Limited(Relocalizing) with the last pose for up to a second after the board
// was lost, then NotAvailable.

#include <ar/pose_source.h>
#include <ar/result.h>

#include <array>
#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

namespace posable::ar {

/// A marker board: each marker's id and its four corners (top left, top right, bottom right,
/// bottom left as printed) in board coordinates, metres, all on one plane.
struct MarkerBoard {
  int dictionary = 16;  // an OpenCV cv::aruco::PREDEFINED_DICTIONARY_NAME (16: DICT_ARUCO_ORIGINAL)
  std::vector<int> ids;
  std::vector<std::array<glm::vec3, 4>> corners;
};

/// Reads a board in the ArUco library's layout file format (`aruco_bc_markers`, as the
/// aruco_chessboard session's chessboardinfo_meters.yml); its coordinates must be metres.
Result<MarkerBoard> read_marker_board(const std::filesystem::path& file, int dictionary);

/// Writes a board in the same format, as YAML (atomically); the name must end in .yml or .yaml.
Status write_marker_board(const MarkerBoard& board, const std::filesystem::path& file);

/// The OpenCV dictionary id for a name such as "DICT_ARUCO_ORIGINAL" or "DICT_4X4_50"; -1 if
/// unknown.
int dictionary_from_name(const std::string& name);

/// Rigid transform from board coordinates to the world: the board centre stays the origin, its
/// first marker's top edge gives +X and the printed side's normal becomes +Y.
glm::dmat4 board_to_world(const MarkerBoard& board);

struct Calibration {
  camera::Intrinsics intrinsics;  // with the image size it was made for
  Distortion distortion;
};

/// Reads an OpenCV FileStorage calibration (image_width, image_height, camera_matrix,
/// distortion_coefficients) in YAML, JSON or XML, with the project's own parser.
Result<Calibration> read_calibration(const std::filesystem::path& file);

/// Writes one in the same layout, as YAML (atomically); the name must end in .yml or .yaml.
Status write_calibration(const Calibration& calibration, const std::filesystem::path& file);

struct MarkerOptions {
  MarkerBoard board;
  Calibration calibration;
  PixelFormat format = PixelFormat::Rgba8;
  bool smoothing = true;
  bool real_time = false;     // video files: pace frames to their rate instead of as fast as asked
  bool loop = false;          // video files: start over at the end
  float plane_extent = 1.0f;  // metres, the ground plane's size around the board for hit tests
};

/// Threading as PoseSource: one thread drives it.
class MarkerSource final : public PoseSource {
 public:
  /// A video file any OpenCV backend reads. Its frames must have the calibration's size.
  static Result<std::unique_ptr<MarkerSource>> open_video(const std::filesystem::path& video,
                                                          const MarkerOptions& options);
  /// A camera by OpenCV index; the capture is asked for the calibration's size.
  static Result<std::unique_ptr<MarkerSource>> open_camera(int index, const MarkerOptions& options);
  ~MarkerSource() override;

  [[nodiscard]] SourceInfo info() const override;
  Update update(CameraFrame& frame) override;

  /// Markers found in the last frame and the RMS reprojection error of its pose, in pixels.
  [[nodiscard]] int last_marker_count() const;
  [[nodiscard]] double last_reprojection_error() const;

  struct Impl;

 private:
  explicit MarkerSource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace posable::ar
