#pragma once
// The test side of the fake ARCore C API (include/arcore_c_api.h): a simulated device whose camera
// replays recorded frames. Tests describe the device (is ARCore installed, camera permission,
// sensor orientation, image and texture intrinsics, how the CPU image's planes are laid out) and
// its frames (timestamp, physical camera pose, tracking state and failure reason, light, planes,
// the image as RGBA, which the fake turns into YUV_420_888 itself), then drive the bridge through
// the C API as an Android app would.
//
// What the fake models from ARCore's reference: availability and the install request round trip,
// session create / configure / resume / pause with their error codes, AR_ERROR_TEXTURE_NOT_SET
// without a camera texture, timestamp 0 while the camera starts after each resume, the camera's
// physical pose (GL axes along the sensor image), image and texture intrinsics, CPU images that
// must be released (a limit on those held at once, DEADLINE_EXCEEDED for an old frame),
// ArFrame_transformCoordinates2d for the display geometry (rotation = sensor orientation minus
// display rotation, then aspect fill), plane finding and light estimation as configured, stable
// trackable handles, subsumed planes, and hit tests sorted nearest first that also return near
// misses outside a plane's polygon (the reference's "geometric leeway"). What it cannot know: the
// half-pixel convention of IMAGE_PIXELS and VIEW (taken as pixel centres at integers, as the
// project's), real timing, GL texture contents, point-cloud hits.
//
// Threading: tests run the fake on one thread.

#include <arcore_c_api.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

namespace posable::fake_arcore {

struct CameraModel {
  float fx = 0.0f;
  float fy = 0.0f;
  float cx = 0.0f;
  float cy = 0.0f;
  int width = 0;
  int height = 0;
};

struct Plane {
  int id = 0;                       // the recording's name for it; the API hands out handles
  glm::mat4 center_to_world{1.0f};  // +Y the normal
  glm::vec2 extent{1.0f};           // full size along X and Z
  bool vertical = false;            // found only when plane finding includes vertical planes
  ArTrackingState state = AR_TRACKING_STATE_TRACKING;
  int subsumed_by = -1;  // id of the plane that absorbed this one, or -1
};

struct Frame {
  std::int64_t timestamp_ns = 0;
  glm::mat4 camera_to_world{1.0f};  // the physical camera: GL axes along the sensor image
  ArTrackingState tracking = AR_TRACKING_STATE_TRACKING;
  ArTrackingFailureReason failure = AR_TRACKING_FAILURE_REASON_NONE;
  bool light_valid = true;
  float pixel_intensity = 0.5f;
  float color_correction[4] = {1.0f, 1.0f, 1.0f, 0.5f};
  std::vector<Plane> planes;
  /// The CPU image as RGBA8 rows (width * 4 bytes each) of the image model's size; none: the
  /// image is not available this frame (AR_ERROR_NOT_YET_AVAILABLE).
  std::shared_ptr<const std::vector<std::uint8_t>> rgba;
};

/// How the CPU image's chroma planes are laid out (all are YUV_420_888).
enum class ChromaLayout {
  InterleavedVu,  // U and V views of one V,U,V,U... buffer, pixel stride 2 (most devices)
  InterleavedUv,  // U,V,U,V..., pixel stride 2
  Planar,         // separate U and V planes, pixel stride 1
};

struct Device {
  ArAvailability availability = AR_AVAILABILITY_SUPPORTED_INSTALLED;
  int checks_before_known = 0;  // answers UNKNOWN_CHECKING this many times first
  bool user_declines_install = false;
  bool camera_permission = true;
  bool camera_in_use = false;  // resume fails with CAMERA_NOT_AVAILABLE
  /// Degrees the sensor image turns clockwise to be upright on the display in its natural
  /// orientation (Android's CameraCharacteristics.SENSOR_ORIENTATION; 90 on most phones).
  int sensor_orientation = 90;
  CameraModel image;    // the CPU image stream
  CameraModel texture;  // the GPU texture stream (same field of view, another resolution)
  ChromaLayout layout = ChromaLayout::InterleavedVu;
  int row_padding = 0;  // extra bytes at the end of each row of every plane
  int max_held_images = 4;
  int startup_updates = 1;  // updates with timestamp 0 after each resume
  std::vector<Frame> frames;
};

/// Replaces the simulated device. Sessions created afterwards see it; call with no sessions open.
void install(Device device);
Device& device();

/// What the app has done to the fake, for tests to check.
struct Observed {
  int sessions_open = 0;
  int images_held = 0;      // acquired and not yet released
  int trackables_held = 0;  // acquired and not yet released
  int cameras_held = 0;
  int objects_open = 0;  // poses, intrinsics, lists, hit results, light estimates, configs, frames
  int install_requests = 0;
  ArPlaneFindingMode plane_finding = AR_PLANE_FINDING_MODE_HORIZONTAL;
  ArLightEstimationMode light_estimation = AR_LIGHT_ESTIMATION_MODE_AMBIENT_INTENSITY;
  ArUpdateMode update_mode = AR_UPDATE_MODE_BLOCKING;
  ArFocusMode focus_mode = AR_FOCUS_MODE_FIXED;
  bool configured = false;
  std::uint32_t texture_name = 0;
  int display_rotation = 0;
  int view_width = 0;
  int view_height = 0;
};
const Observed& observed();

/// The clockwise rotation of the image in the view that the fake applies for a display rotation
/// (Surface ROTATION_0..270 as 0..3).
int image_rotation(int surface_rotation);

}  // namespace posable::fake_arcore
