#pragma once
// ARKit's frame as plain data, and its conversion to the project's frames. arkit_source.mm only
// copies ARFrame / ARCamera / ARLightEstimate / ARPlaneAnchor properties and the captured
// CVPixelBuffer's planes into an ArkitFrameData; everything else (axes, intrinsics, tracking
// states, planes, light, YCbCr) happens here, in C++ that is built and tested on every platform.
// Which ARKit property fills which field is listed in ar/README.md.
//
// Threading: an ArkitFrames belongs to its source and is used on the frame-loop thread.

#include <ar/device_frame.h>
#include <ar/pose_source.h>
#include <ar/yuv_image.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace posable::ar {

/// ARTrackingState's cases, in ARKit's order.
enum class ArkitTrackingState { NotAvailable = 0, Limited = 1, Normal = 2 };

/// ARTrackingStateReason's cases, in ARKit's order.
enum class ArkitTrackingReason {
  None = 0,
  Initializing = 1,
  ExcessiveMotion = 2,
  InsufficientFeatures = 3,
  Relocalizing = 4,
};

/// UIInterfaceOrientation's cases, in UIKit's order (Unknown = 0).
enum class InterfaceOrientation {
  Unknown = 0,
  Portrait = 1,
  PortraitUpsideDown = 2,
  LandscapeLeft = 3,   // home button (or the bottom edge) on the left
  LandscapeRight = 4,  // home button on the right: the camera sensor's own orientation
};

struct ArkitPlaneAnchor {
  std::array<std::uint8_t, 16> identifier{};  // ARAnchor.identifier's UUID bytes
  std::array<float, 16> transform{};          // ARAnchor.transform, simd column-major
  std::array<float, 3> center{};              // ARPlaneAnchor.center, in the anchor's frame
  std::array<float, 3> extent{};              // ARPlaneAnchor.extent (x, y = 0, z)
};

/// The captured image's two planes (kCVPixelFormatType_420YpCbCr8BiPlanar{Full,Video}Range):
/// luma, and interleaved Cb, Cr at half size. Pointers stay valid while `owner` lives (the
/// pixel buffer, retained and locked for reading).
struct ArkitCapturedImage {
  const std::uint8_t* luma = nullptr;
  int luma_width = 0;
  int luma_height = 0;
  int luma_bytes_per_row = 0;
  const std::uint8_t* chroma = nullptr;
  int chroma_width = 0;  // Cb, Cr pairs per row
  int chroma_height = 0;
  int chroma_bytes_per_row = 0;
  bool full_range = true;  // 420f (ARKit's usual) rather than 420v
  bool bt709 = false;      // kCVImageBufferYCbCrMatrix_ITU_R_709_2 rather than 601
  std::shared_ptr<const void> owner;
};

struct ArkitFrameData {
  double timestamp = 0.0;                    // ARFrame.timestamp, seconds
  std::array<float, 16> camera_transform{};  // ARCamera.transform, simd column-major
  std::array<float, 9> intrinsics{};         // ARCamera.intrinsics, simd column-major 3x3
  float image_width = 0.0f;                  // ARCamera.imageResolution
  float image_height = 0.0f;
  ArkitTrackingState tracking_state = ArkitTrackingState::NotAvailable;
  ArkitTrackingReason tracking_reason = ArkitTrackingReason::None;
  bool has_light = false;                     // ARFrame.lightEstimate is not nil
  double ambient_intensity = 1000.0;          // lumens
  double ambient_color_temperature = 6500.0;  // kelvin
  std::vector<ArkitPlaneAnchor> planes;       // the frame's ARPlaneAnchors
  std::optional<ArkitCapturedImage> image;    // capturedImage, when CPU frames are wanted
};

/// ArkitFrameData -> DeviceFrame: the pose (ARKit's camera transform is already camera-to-world
/// with GL camera axes along the sensor image, +Y-up world, metres), intrinsics (fx [0][0], fy
/// [1][1], cx [2][0], cy [2][1], for imageResolution), tracking (ARKit always gives a pose, and a
/// reason with Limited), light, plane centres (anchor transform x translation by `center`) and the
/// captured image's planes as a YuvImage.
DeviceFrame to_device_frame(const ArkitFrameData& data);

/// The clockwise rotation that shows ARKit's captured image upright in a view of this interface
/// orientation (what ARFrame.displayTransform(for:viewportSize:) applies): LandscapeRight 0,
/// Portrait 90, LandscapeLeft 180, PortraitUpsideDown 270; Unknown as Portrait.
int arkit_image_rotation(InterfaceOrientation orientation);

/// The frame stream of an ARSession: new frames only (ARKit hands the same ARFrame until the
/// next camera image), assembled as every bridge does.
class ArkitFrames {
 public:
  explicit ArkitFrames(ImageDelivery delivery = ImageDelivery::Rgba) : assembler_(delivery) {}
  /// NewFrame (`out` filled) when `data.timestamp` differs from the last one; Waiting otherwise.
  Update push(const ArkitFrameData& data, CameraFrame& out);
  /// Whether a frame with this timestamp would be new (so the reader can skip copying it).
  [[nodiscard]] bool is_new(double timestamp) const {
    return !last_timestamp_ || *last_timestamp_ != timestamp;
  }
  [[nodiscard]] const FrameAssembler& assembler() const { return assembler_; }
  [[nodiscard]] ImageDelivery delivery() const { return assembler_.delivery(); }

 private:
  FrameAssembler assembler_;
  std::optional<double> last_timestamp_;
};

}  // namespace posable::ar
