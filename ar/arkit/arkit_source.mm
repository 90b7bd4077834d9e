// ARKit's objects copied into plain structs (ar/arkit_frames.h); nothing else happens here.
// Written for -Wall -Wextra -Wpedantic -Wold-style-cast -Werror and ARC: no casts between
// Objective-C and C pointers, no C-style casts.
#import <ARKit/ARKit.h>
#import <CoreVideo/CoreVideo.h>
#include <ar/arkit_source.h>

#include <cstring>
#include <memory>
#include <optional>

namespace posable::ar {
namespace {

std::array<float, 16> to_array(simd_float4x4 m) {
  std::array<float, 16> out{};
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) out[static_cast<std::size_t>(4 * c + r)] = m.columns[c][r];
  }
  return out;
}

std::array<float, 9> to_array(simd_float3x3 m) {
  std::array<float, 9> out{};
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) out[static_cast<std::size_t>(3 * c + r)] = m.columns[c][r];
  }
  return out;
}

ArkitTrackingState tracking_state(ARTrackingState state) {
  switch (state) {
    case ARTrackingStateNormal:
      return ArkitTrackingState::Normal;
    case ARTrackingStateLimited:
      return ArkitTrackingState::Limited;
    case ARTrackingStateNotAvailable:
      return ArkitTrackingState::NotAvailable;
  }
  return ArkitTrackingState::NotAvailable;
}

ArkitTrackingReason tracking_reason(ARTrackingStateReason reason) {
  switch (reason) {
    case ARTrackingStateReasonInitializing:
      return ArkitTrackingReason::Initializing;
    case ARTrackingStateReasonExcessiveMotion:
      return ArkitTrackingReason::ExcessiveMotion;
    case ARTrackingStateReasonInsufficientFeatures:
      return ArkitTrackingReason::InsufficientFeatures;
    case ARTrackingStateReasonRelocalizing:
      return ArkitTrackingReason::Relocalizing;
    case ARTrackingStateReasonNone:
      return ArkitTrackingReason::None;
  }
  return ArkitTrackingReason::None;
}

// Keeps a captured pixel buffer retained and locked for reading while frames point into it.
class LockedPixelBuffer {
 public:
  explicit LockedPixelBuffer(CVPixelBufferRef buffer) : buffer_(CVPixelBufferRetain(buffer)) {
    CVPixelBufferLockBaseAddress(buffer_, kCVPixelBufferLock_ReadOnly);
  }
  ~LockedPixelBuffer() {
    CVPixelBufferUnlockBaseAddress(buffer_, kCVPixelBufferLock_ReadOnly);
    CVPixelBufferRelease(buffer_);
  }
  LockedPixelBuffer(const LockedPixelBuffer&) = delete;
  LockedPixelBuffer& operator=(const LockedPixelBuffer&) = delete;
  [[nodiscard]] CVPixelBufferRef get() const { return buffer_; }

 private:
  CVPixelBufferRef buffer_;
};

std::optional<ArkitCapturedImage> read_image(CVPixelBufferRef buffer) {
  if (buffer == nullptr) return std::nullopt;
  const OSType format = CVPixelBufferGetPixelFormatType(buffer);
  const bool full_range = format == kCVPixelFormatType_420YpCbCr8BiPlanarFullRange;
  if (!full_range && format != kCVPixelFormatType_420YpCbCr8BiPlanarVideoRange) {
    return std::nullopt;
  }
  if (CVPixelBufferGetPlaneCount(buffer) != 2) return std::nullopt;
  auto locked = std::make_shared<LockedPixelBuffer>(buffer);
  CVPixelBufferRef b = locked->get();
  ArkitCapturedImage image;
  image.luma = static_cast<const std::uint8_t*>(CVPixelBufferGetBaseAddressOfPlane(b, 0));
  image.luma_width = static_cast<int>(CVPixelBufferGetWidthOfPlane(b, 0));
  image.luma_height = static_cast<int>(CVPixelBufferGetHeightOfPlane(b, 0));
  image.luma_bytes_per_row = static_cast<int>(CVPixelBufferGetBytesPerRowOfPlane(b, 0));
  image.chroma = static_cast<const std::uint8_t*>(CVPixelBufferGetBaseAddressOfPlane(b, 1));
  image.chroma_width = static_cast<int>(CVPixelBufferGetWidthOfPlane(b, 1));
  image.chroma_height = static_cast<int>(CVPixelBufferGetHeightOfPlane(b, 1));
  image.chroma_bytes_per_row = static_cast<int>(CVPixelBufferGetBytesPerRowOfPlane(b, 1));
  image.full_range = full_range;
  // ARKit tags its captured images with the ITU-R 601 matrix (as Apple's AR templates convert).
  image.bt709 = false;
  image.owner = std::move(locked);
  return image;
}

ArkitFrameData read_frame(ARFrame* frame, bool with_image) {
  ArkitFrameData data;
  ARCamera* camera = frame.camera;
  data.timestamp = frame.timestamp;
  data.camera_transform = to_array(camera.transform);
  data.intrinsics = to_array(camera.intrinsics);
  data.image_width = static_cast<float>(camera.imageResolution.width);
  data.image_height = static_cast<float>(camera.imageResolution.height);
  data.tracking_state = tracking_state(camera.trackingState);
  data.tracking_reason = tracking_reason(camera.trackingStateReason);
  if (ARLightEstimate* light = frame.lightEstimate) {
    data.has_light = true;
    data.ambient_intensity = light.ambientIntensity;
    data.ambient_color_temperature = light.ambientColorTemperature;
  }
  for (ARAnchor* anchor in frame.anchors) {
    if (![anchor isKindOfClass:[ARPlaneAnchor class]]) continue;
    id object = anchor;  // an id converts to any object pointer without a cast
    ARPlaneAnchor* plane = object;
    ArkitPlaneAnchor p;
    uuid_t bytes;
    [plane.identifier getUUIDBytes:bytes];
    std::memcpy(p.identifier.data(), bytes, p.identifier.size());
    p.transform = to_array(plane.transform);
    p.center = {plane.center.x, plane.center.y, plane.center.z};
    p.extent = {plane.extent.x, plane.extent.y, plane.extent.z};
    data.planes.push_back(p);
  }
  if (with_image) data.image = read_image(frame.capturedImage);
  return data;
}

}  // namespace

struct ArkitSource::Impl {
  ARSession* session = nil;
  ArkitFrames frames;
  camera::Intrinsics last_intrinsics;
  explicit Impl(ImageDelivery delivery) : frames(delivery) {}
};

std::unique_ptr<ArkitSource> ArkitSource::create(ARSession* session, ImageDelivery image) {
  auto impl = std::make_unique<Impl>(image);
  impl->session = session;
  return std::unique_ptr<ArkitSource>(new ArkitSource(std::move(impl)));
}

ArkitSource::ArkitSource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ArkitSource::~ArkitSource() = default;

SourceInfo ArkitSource::info() const {
  SourceInfo info;
  info.name = "ARKit";
  info.intrinsics = impl_->last_intrinsics;
  info.live = true;
  info.nominal_fps = 60.0;
  return info;
}

Update ArkitSource::update(CameraFrame& frame) {
  @autoreleasepool {
    ARFrame* f = impl_->session.currentFrame;
    if (f == nil || !impl_->frames.is_new(f.timestamp)) return {FrameStatus::Waiting, {}};
    const ArkitFrameData data = read_frame(f, impl_->frames.delivery() != ImageDelivery::None);
    const Update u = impl_->frames.push(data, frame);
    impl_->last_intrinsics = frame.intrinsics;
    return u;
  }
}

}  // namespace posable::ar
