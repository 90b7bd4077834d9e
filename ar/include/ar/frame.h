#pragma once
// One camera frame as plain data, mirroring what ARKit's ARFrame/ARCamera and ARCore's
// ArFrame/ArCamera give: timestamp, CPU image, intrinsics of that image, camera-to-world pose,
// tracking state with its reason, light estimate and detected planes.
//
// Conventions: world right-handed, metres, +Y up. Camera +X right, +Y up, looking down -Z
// (OpenGL). Intrinsics (camera::Intrinsics) in pixels of the camera image, origin at the top left,
// +y down, pixel centres at integer coordinates (OpenCV). Images are pinhole: any lens distortion
// has been removed before a frame leaves a source.

#include <camera/intrinsics.h>

#include <ar/yuv_image.h>

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <vector>

namespace posable::ar {

/// OpenCV's distortion model (k1, k2, p1, p2, k3); all zero for a pinhole image.
struct Distortion {
  double k1 = 0.0;
  double k2 = 0.0;
  double p1 = 0.0;
  double p2 = 0.0;
  double k3 = 0.0;
  [[nodiscard]] bool is_zero() const {
    return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0;
  }
};

enum class PixelFormat { Rgb8, Rgba8 };

/// A CPU image, row 0 at the top. `stride` is in bytes per row (at least width * channels).
/// The pixels are shared and immutable, so a frame can be handed to another thread cheaply.
struct CpuImage {
  PixelFormat format = PixelFormat::Rgba8;
  int width = 0;
  int height = 0;
  int stride = 0;
  std::shared_ptr<const std::vector<std::uint8_t>> pixels;

  [[nodiscard]] bool empty() const { return !pixels || width <= 0 || height <= 0; }
  [[nodiscard]] int channels() const { return format == PixelFormat::Rgb8 ? 3 : 4; }
  [[nodiscard]] const std::uint8_t* data() const { return pixels ? pixels->data() : nullptr; }
};

/// ARKit ARCamera.TrackingState / ARCore ArTrackingState with ArTrackingFailureReason.
enum class TrackingState { Normal, Limited, NotAvailable };
enum class TrackingReason {
  None,  // with Normal and NotAvailable
  Initializing,
  ExcessiveMotion,
  InsufficientFeatures,
  Relocalizing,
};

struct Tracking {
  TrackingState state = TrackingState::NotAvailable;
  TrackingReason reason = TrackingReason::None;
  /// True when camera_to_world is usable for drawing (Normal, or Limited with a pose).
  [[nodiscard]] bool has_pose() const { return state != TrackingState::NotAvailable; }
};

/// Ambient light. `ambient_intensity` is normalized: 1 is a neutral, well-lit scene (ARKit
/// ambientIntensity 1000 lm; ARCore pixel intensity 0.5). `color` is a linear RGB tint with its
/// largest component 1.
struct LightEstimate {
  bool valid = false;
  float ambient_intensity = 1.0f;
  glm::vec3 color{1.0f};
};

/// A detected plane, as ARPlaneAnchor / ArPlane: `center_to_world` places the plane's own frame,
/// whose +Y is the plane normal and whose X and Z span the plane; `extent` is the full size along
/// X and Z in metres (the plane covers |x| <= extent.x / 2, |z| <= extent.y / 2).
struct Plane {
  int id = 0;
  glm::mat4 center_to_world{1.0f};
  glm::vec2 extent{0.0f};
};

struct CameraFrame {
  std::int64_t index = -1;  // position in the source's stream, from 0
  double timestamp = 0.0;   // seconds on the source's clock
  CpuImage image;
  /// The camera's own YCbCr planes, for sources that deliver them (the phone bridges when asked):
  /// the renderer can upload them without a conversion on the CPU. Same size as `image` when
  /// both are set; either may be empty.
  YuvImage yuv;
  /// For sources whose image stays on the GPU (a phone's camera texture, ImageDelivery::None):
  /// where the view's corners (bottom-left, bottom-right, top-left, top-right) lie in that texture,
  /// in its normalized coordinates, as the platform maps them. The renderer samples the texture
  /// there (render::CameraTexture).
  std::optional<std::array<glm::vec2, 4>> texture_corners;
  camera::Intrinsics intrinsics;  // of `image` and `yuv`, or of the camera texture
  glm::mat4 camera_to_world{1.0f};
  Tracking tracking;
  LightEstimate light;
  std::vector<Plane> planes;
};

/// Names for messages and files: "normal", "limited", "not_available"; "initializing", ...
const char* to_string(TrackingState state);
const char* to_string(TrackingReason reason);

}  // namespace posable::ar
