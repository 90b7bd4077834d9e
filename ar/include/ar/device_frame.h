#pragma once
// What the ARKit and ARCore bridges do alike, in plain C++ that is tested on the desktop. A
// bridge's SDK-facing file only reads its SDK's objects into a DeviceFrame (already in the
// project's axes: both SDKs give camera-to-world poses with GL camera axes in a +Y-up world, in
// metres); the FrameAssembler turns that into the CameraFrame every PoseSource delivers: frame
// numbering, the pose kept while tracking is lost, the tracking reason a device leaves out, plane
// ids that stay the same from frame to frame, and the camera image as RGBA or as the device's YCbCr
// planes. Which SDK call fills which field is listed in ar/README.md.
//
// Threading: a FrameAssembler belongs to its source and is used on the source's thread. The free
// functions are thread-safe.

#include <ar/frame.h>
#include <ar/pose_source.h>
#include <ar/yuv_image.h>

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace posable::ar {

/// An SDK's identity for a plane: ARCore's ArTrackable handle (in `lo`), ARKit's anchor UUID (16
/// bytes, big-endian halves).
struct PlaneKey {
  std::uint64_t hi = 0;
  std::uint64_t lo = 0;
  friend bool operator==(const PlaneKey&, const PlaneKey&) = default;
};

struct DevicePlane {
  PlaneKey key;
  glm::mat4 center_to_world{1.0f};  // +Y the normal, X and Z spanning the plane
  glm::vec2 extent{0.0f};           // full size along the plane's X and Z, metres
};

struct DeviceFrame {
  double timestamp = 0.0;  // seconds
  /// Camera-to-world with GL camera axes aligned with the image's rows and columns (+X along the
  /// rows, +Y up the columns), +Y-up world, metres. Only meaningful while state is Normal or
  /// Limited with a pose (`pose_valid`).
  glm::mat4 camera_to_world{1.0f};
  bool pose_valid = true;
  camera::Intrinsics
      intrinsics;  // of the image the source delivers (the CPU image or the GPU texture)
  TrackingState state = TrackingState::NotAvailable;
  /// With Limited: the device's reason, or nothing where the device gives none (ARCore reports
  /// NONE while paused); the assembler then says Initializing before the first tracked frame and
  /// Relocalizing after it.
  std::optional<TrackingReason> reason;
  LightEstimate light;
  std::vector<DevicePlane> planes;
  YuvImage image;  // the CPU image, when the bridge read one
  /// With ImageDelivery::None: where the view's corners (bottom-left, bottom-right, top-left,
  /// top-right) lie in the device's camera texture, as the device maps them.
  std::optional<std::array<glm::vec2, 4>> texture_corners;
};

/// What a bridge hands on of the camera image.
enum class ImageDelivery {
  Rgba,  // converted to RGBA8 on the CPU (CameraFrame::image): what the renderer's CPU path takes
  Yuv,   // the device's planes as they are (CameraFrame::yuv): no conversion, no copy
  None,  // no CPU image: the renderer draws the device's camera texture itself
};

class FrameAssembler {
 public:
  explicit FrameAssembler(ImageDelivery delivery = ImageDelivery::Rgba) : delivery_(delivery) {}

  /// Fills `out` from `in`: index counting from 0, timestamp, intrinsics, the pose (the last valid
  /// one while tracking has none, identity before the first), the tracking state with the reason
  /// inferred where the device gave none, light, planes with ids stable for the session (given in
  /// first-seen order from 0), and the image as `delivery` says. Returns NewFrame, or Failed with a
  /// message when the image's planes are unusable (the rest of the frame is still filled).
  Update assemble(const DeviceFrame& in, CameraFrame& out);

  /// The id a plane key was given, or -1 for a key not seen yet.
  [[nodiscard]] int plane_id(const PlaneKey& key) const;

  [[nodiscard]] ImageDelivery delivery() const { return delivery_; }
  void set_delivery(ImageDelivery delivery) { delivery_ = delivery; }
  [[nodiscard]] bool ever_tracked() const { return ever_tracked_; }

 private:
  int assign_plane_id(const PlaneKey& key);

  ImageDelivery delivery_;
  std::int64_t next_index_ = 0;
  bool ever_tracked_ = false;
  glm::mat4 last_pose_{1.0f};
  std::vector<std::pair<PlaneKey, int>> plane_ids_;
};

/// ARCore's ambient light (ArLightEstimate_getPixelIntensity, _getColorCorrection RGBA) in the
/// project's terms: intensity / 0.5 (0.5 is a neutral scene), colour scaled to a largest
/// component of 1.
LightEstimate light_from_arcore(float pixel_intensity, const float color_correction[4]);

/// ARKit's ambient light (ARLightEstimate.ambientIntensity in lumens, 1000 neutral, and
/// .ambientColorTemperature in kelvin, 6500 neutral) in the project's terms.
LightEstimate light_from_arkit(double ambient_intensity, double color_temperature_kelvin);

/// A correlated colour temperature (kelvin, clamped to 1000..40000) as a linear RGB tint with its
/// largest component 1 (a fit of the Planckian locus, good to a few percent).
glm::vec3 color_temperature_to_rgb(float kelvin);

/// The clockwise rotation (0, 90, 180 or 270) that a device's own image-to-view mapping applies,
/// from the direction the image's +x axis points in the view (+x right, +y down): right 0, down
/// 90, left 180, up 270. -1 when the direction is not near an axis.
int rotation_from_image_axis(glm::vec2 image_x_in_view);

}  // namespace posable::ar
