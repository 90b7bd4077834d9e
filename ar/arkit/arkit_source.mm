#import <ARKit/ARKit.h>
#import <CoreVideo/CoreVideo.h>
#include <ar/arkit_source.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace posable::ar {
namespace {

glm::mat4 to_glm(simd_float4x4 m) {
  glm::mat4 out;
  for (int c = 0; c < 4; ++c)
    out[c] = glm::vec4(m.columns[c][0], m.columns[c][1], m.columns[c][2], m.columns[c][3]);
  return out;
}

// Correlated colour temperature (kelvin) to a linear RGB tint with its largest component 1
// (a fit of the Planckian locus, good to a few percent over 1000..40000 K).
glm::vec3 kelvin_to_rgb(float kelvin) {
  const float t = std::clamp(kelvin, 1000.0f, 40000.0f) / 100.0f;
  float r = t <= 66.0f ? 1.0f : 1.29293618f * std::pow(t - 60.0f, -0.1332047592f);
  float g = t <= 66.0f ? 0.39008157f * std::log(t) - 0.63184144f
                       : 1.12989086f * std::pow(t - 60.0f, -0.0755148492f);
  float b =
      t >= 66.0f ? 1.0f : (t <= 19.0f ? 0.0f : 0.54320678f * std::log(t - 10.0f) - 1.19625408f);
  glm::vec3 c = glm::clamp(glm::vec3(r, g, b), 0.0f, 1.0f);
  c = glm::pow(c, glm::vec3(2.2f));  // the fit is in display (sRGB-like) values
  return c / std::max({c.x, c.y, c.z, 1e-6f});
}

// ARKit's captured image is 4:2:0 YCbCr, full range
// (kCVPixelFormatType_420YpCbCr8BiPlanarFullRange).
CpuImage to_rgba(CVPixelBufferRef buffer) {
  CpuImage image;
  CVPixelBufferLockBaseAddress(buffer, kCVPixelBufferLock_ReadOnly);
  const auto w = static_cast<int>(CVPixelBufferGetWidthOfPlane(buffer, 0));
  const auto h = static_cast<int>(CVPixelBufferGetHeightOfPlane(buffer, 0));
  const auto* y_plane =
      static_cast<const std::uint8_t*>(CVPixelBufferGetBaseAddressOfPlane(buffer, 0));
  const auto* uv_plane =
      static_cast<const std::uint8_t*>(CVPixelBufferGetBaseAddressOfPlane(buffer, 1));
  const std::size_t y_stride = CVPixelBufferGetBytesPerRowOfPlane(buffer, 0);
  const std::size_t uv_stride = CVPixelBufferGetBytesPerRowOfPlane(buffer, 1);
  auto pixels = std::make_shared<std::vector<std::uint8_t>>(static_cast<std::size_t>(w) * h * 4);
  for (int row = 0; row < h; ++row) {
    const std::uint8_t* yr = y_plane + row * y_stride;
    const std::uint8_t* uvr = uv_plane + (row / 2) * uv_stride;
    std::uint8_t* out = pixels->data() + static_cast<std::size_t>(row) * w * 4;
    for (int x = 0; x < w; ++x) {
      const float yy = yr[x];
      const float cb = uvr[(x / 2) * 2] - 128.0f;
      const float cr = uvr[(x / 2) * 2 + 1] - 128.0f;
      out[4 * x + 0] = static_cast<std::uint8_t>(std::clamp(yy + 1.402f * cr, 0.0f, 255.0f));
      out[4 * x + 1] =
          static_cast<std::uint8_t>(std::clamp(yy - 0.344136f * cb - 0.714136f * cr, 0.0f, 255.0f));
      out[4 * x + 2] = static_cast<std::uint8_t>(std::clamp(yy + 1.772f * cb, 0.0f, 255.0f));
      out[4 * x + 3] = 255;
    }
  }
  CVPixelBufferUnlockBaseAddress(buffer, kCVPixelBufferLock_ReadOnly);
  image.format = PixelFormat::Rgba8;
  image.width = w;
  image.height = h;
  image.stride = w * 4;
  image.pixels = std::move(pixels);
  return image;
}

}  // namespace

struct ArkitSource::Impl {
  ARSession* session = nil;
  bool cpu_image = true;
  NSTimeInterval last_timestamp = -1.0;
  std::int64_t index = 0;
};

std::unique_ptr<ArkitSource> ArkitSource::create(void* ar_session, bool cpu_image) {
  auto impl = std::make_unique<Impl>();
  impl->session = (__bridge ARSession*)ar_session;
  impl->cpu_image = cpu_image;
  return std::unique_ptr<ArkitSource>(new ArkitSource(std::move(impl)));
}

ArkitSource::ArkitSource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ArkitSource::~ArkitSource() = default;

SourceInfo ArkitSource::info() const {
  SourceInfo info;
  info.name = "ARKit";
  info.live = true;
  info.nominal_fps = 60.0;
  return info;
}

Update ArkitSource::update(CameraFrame& frame) {
  ARFrame* f = impl_->session.currentFrame;
  if (f == nil) return {FrameStatus::Waiting, {}};
  if (f.timestamp == impl_->last_timestamp) return {FrameStatus::Waiting, {}};
  impl_->last_timestamp = f.timestamp;
  ARCamera* camera = f.camera;

  frame.index = impl_->index++;
  frame.timestamp = f.timestamp;
  // intrinsics: column-major 3x3, fx = [0][0], fy = [1][1], cx = [2][0], cy = [2][1], in pixels of
  // the captured image of imageResolution.
  const simd_float3x3 k = camera.intrinsics;
  frame.intrinsics = {k.columns[0][0],
                      k.columns[1][1],
                      k.columns[2][0],
                      k.columns[2][1],
                      static_cast<int>(camera.imageResolution.width),
                      static_cast<int>(camera.imageResolution.height)};
  frame.image = impl_->cpu_image ? to_rgba(f.capturedImage) : CpuImage{};
  // ARKit's camera transform is camera-to-world with the GL camera axes (+X along the sensor's
  // long side, +Y up, looking down -Z) in a +Y-up world, metres: the project's conventions.
  frame.camera_to_world = to_glm(camera.transform);

  switch (camera.trackingState) {
    case ARTrackingStateNormal:
      frame.tracking = {TrackingState::Normal, TrackingReason::None};
      break;
    case ARTrackingStateLimited: {
      TrackingReason reason = TrackingReason::Initializing;
      switch (camera.trackingStateReason) {
        case ARTrackingStateReasonExcessiveMotion:
          reason = TrackingReason::ExcessiveMotion;
          break;
        case ARTrackingStateReasonInsufficientFeatures:
          reason = TrackingReason::InsufficientFeatures;
          break;
        case ARTrackingStateReasonRelocalizing:
          reason = TrackingReason::Relocalizing;
          break;
        default:
          break;
      }
      frame.tracking = {TrackingState::Limited, reason};
      break;
    }
    default:
      frame.tracking = {TrackingState::NotAvailable, TrackingReason::None};
      break;
  }

  frame.light = {};
  if (ARLightEstimate* light = f.lightEstimate) {
    frame.light.valid = true;
    frame.light.ambient_intensity = static_cast<float>(light.ambientIntensity / 1000.0);
    frame.light.color = kelvin_to_rgb(static_cast<float>(light.ambientColorTemperature));
  }

  frame.planes.clear();
  for (ARAnchor* anchor in f.anchors) {
    if (![anchor isKindOfClass:[ARPlaneAnchor class]]) continue;
    ARPlaneAnchor* plane = (ARPlaneAnchor*)anchor;
    Plane p;
    p.id = static_cast<int>(std::hash<std::string>{}(plane.identifier.UUIDString.UTF8String) &
                            0x7fffffff);
    // The anchor's transform places its frame; `center` offsets the plane's centre within it.
    glm::mat4 centre(1.0f);
    centre[3] = glm::vec4(plane.center.x, plane.center.y, plane.center.z, 1.0f);
    p.center_to_world = to_glm(plane.transform) * centre;
    p.extent = {plane.extent.x, plane.extent.z};
    frame.planes.push_back(p);
  }
  return {FrameStatus::NewFrame, {}};
}

}  // namespace posable::ar
