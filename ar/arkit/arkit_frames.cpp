#include <ar/arkit_frames.h>

#include <cmath>

namespace posable::ar {
namespace {

glm::mat4 column_major(const std::array<float, 16>& m) {
  glm::mat4 out;
  for (int c = 0; c < 4; ++c) {
    const auto i = 4 * static_cast<std::size_t>(c);
    out[c] = glm::vec4(m[i], m[i + 1], m[i + 2], m[i + 3]);
  }
  return out;
}

std::uint64_t big_endian(const std::uint8_t* bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | bytes[i];
  return v;
}

}  // namespace

DeviceFrame to_device_frame(const ArkitFrameData& data) {
  DeviceFrame out;
  out.timestamp = data.timestamp;
  out.camera_to_world = column_major(data.camera_transform);
  // simd_float3x3 columns: [0] = (fx, 0, 0), [1] = (0, fy, 0), [2] = (cx, cy, 1).
  out.intrinsics = {data.intrinsics[0],
                    data.intrinsics[4],
                    data.intrinsics[6],
                    data.intrinsics[7],
                    static_cast<int>(std::lround(data.image_width)),
                    static_cast<int>(std::lround(data.image_height))};
  switch (data.tracking_state) {
    case ArkitTrackingState::Normal:
      out.state = TrackingState::Normal;
      break;
    case ArkitTrackingState::Limited:
      out.state = TrackingState::Limited;
      switch (data.tracking_reason) {
        case ArkitTrackingReason::Initializing:
          out.reason = TrackingReason::Initializing;
          break;
        case ArkitTrackingReason::ExcessiveMotion:
          out.reason = TrackingReason::ExcessiveMotion;
          break;
        case ArkitTrackingReason::InsufficientFeatures:
          out.reason = TrackingReason::InsufficientFeatures;
          break;
        case ArkitTrackingReason::Relocalizing:
          out.reason = TrackingReason::Relocalizing;
          break;
        case ArkitTrackingReason::None:
          break;
      }
      break;
    case ArkitTrackingState::NotAvailable:
      out.state = TrackingState::NotAvailable;
      break;
  }
  // ARKit's transform is usable while limited (ARKit draws with it); not when not available.
  out.pose_valid = data.tracking_state != ArkitTrackingState::NotAvailable;
  if (data.has_light) {
    out.light = light_from_arkit(data.ambient_intensity, data.ambient_color_temperature);
  }
  out.planes.reserve(data.planes.size());
  for (const ArkitPlaneAnchor& a : data.planes) {
    DevicePlane p;
    p.key = {big_endian(a.identifier.data()), big_endian(a.identifier.data() + 8)};
    glm::mat4 centre(1.0f);
    centre[3] = glm::vec4(a.center[0], a.center[1], a.center[2], 1.0f);
    p.center_to_world = column_major(a.transform) * centre;
    p.extent = {a.extent[0], a.extent[2]};
    out.planes.push_back(p);
  }
  if (data.image) {
    const ArkitCapturedImage& c = *data.image;
    YuvImage& y = out.image;
    y.width = c.luma_width;
    y.height = c.luma_height;
    y.y = {c.luma, c.luma_width, c.luma_height, c.luma_bytes_per_row, 1};
    // Cb, Cr interleaved in one plane: Cb first (NV12).
    y.cb = {c.chroma, c.chroma_width, c.chroma_height, c.chroma_bytes_per_row, 2};
    y.cr = {c.chroma != nullptr ? c.chroma + 1 : nullptr, c.chroma_width, c.chroma_height,
            c.chroma_bytes_per_row, 2};
    y.range = c.full_range ? YuvRange::Full : YuvRange::Video;
    y.matrix = c.bt709 ? YuvMatrix::Bt709 : YuvMatrix::Bt601;
    y.owner = c.owner;
  }
  return out;
}

int arkit_image_rotation(InterfaceOrientation orientation) {
  switch (orientation) {
    case InterfaceOrientation::LandscapeRight:
      return 0;
    case InterfaceOrientation::LandscapeLeft:
      return 180;
    case InterfaceOrientation::PortraitUpsideDown:
      return 270;
    case InterfaceOrientation::Portrait:
    case InterfaceOrientation::Unknown:
      return 90;
  }
  return 90;
}

Update ArkitFrames::push(const ArkitFrameData& data, CameraFrame& out) {
  if (!is_new(data.timestamp)) return {FrameStatus::Waiting, {}};
  last_timestamp_ = data.timestamp;
  return assembler_.assemble(to_device_frame(data), out);
}

}  // namespace posable::ar
