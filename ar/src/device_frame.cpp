#include <ar/device_frame.h>
#include <ar/yuv.h>

#include <algorithm>
#include <cmath>

namespace posable::ar {

int FrameAssembler::plane_id(const PlaneKey& key) const {
  for (const auto& [k, id] : plane_ids_) {
    if (k == key) return id;
  }
  return -1;
}

int FrameAssembler::assign_plane_id(const PlaneKey& key) {
  if (const int id = plane_id(key); id >= 0) return id;
  const int id = static_cast<int>(plane_ids_.size());
  plane_ids_.emplace_back(key, id);
  return id;
}

Update FrameAssembler::assemble(const DeviceFrame& in, CameraFrame& out) {
  out.index = next_index_++;
  out.timestamp = in.timestamp;
  out.intrinsics = in.intrinsics;

  const bool has_pose = in.pose_valid && in.state != TrackingState::NotAvailable;
  if (has_pose) last_pose_ = in.camera_to_world;
  out.camera_to_world = last_pose_;

  switch (in.state) {
    case TrackingState::Normal:
      out.tracking = {TrackingState::Normal, TrackingReason::None};
      ever_tracked_ = true;
      break;
    case TrackingState::Limited: {
      TrackingReason reason =
          ever_tracked_ ? TrackingReason::Relocalizing : TrackingReason::Initializing;
      if (in.reason && *in.reason != TrackingReason::None) reason = *in.reason;
      out.tracking = {TrackingState::Limited, reason};
      break;
    }
    case TrackingState::NotAvailable:
      out.tracking = {TrackingState::NotAvailable, TrackingReason::None};
      break;
  }

  out.light = in.light;
  out.planes.clear();
  out.planes.reserve(in.planes.size());
  for (const DevicePlane& p : in.planes) {
    Plane plane;
    plane.id = assign_plane_id(p.key);
    plane.center_to_world = p.center_to_world;
    plane.extent = p.extent;
    out.planes.push_back(plane);
  }

  out.image = {};
  out.yuv = {};
  out.texture_corners = delivery_ == ImageDelivery::None ? in.texture_corners : std::nullopt;
  if (delivery_ == ImageDelivery::None || in.image.empty()) return {FrameStatus::NewFrame, {}};
  if (Status s = check_yuv(in.image); !s) {
    return {FrameStatus::Failed, s.message()};
  }
  if (delivery_ == ImageDelivery::Yuv) {
    out.yuv = in.image;
  } else {
    out.image = yuv_to_rgba(in.image);
  }
  return {FrameStatus::NewFrame, {}};
}

LightEstimate light_from_arcore(float pixel_intensity, const float color_correction[4]) {
  LightEstimate light;
  light.valid = true;
  light.ambient_intensity = std::max(pixel_intensity, 0.0f) / 0.5f;
  const glm::vec3 c = glm::max(
      glm::vec3(color_correction[0], color_correction[1], color_correction[2]), glm::vec3(0.0f));
  const float top = std::max({c.x, c.y, c.z});
  light.color = top > 1e-6f ? c / top : glm::vec3(1.0f);
  return light;
}

LightEstimate light_from_arkit(double ambient_intensity, double color_temperature_kelvin) {
  LightEstimate light;
  light.valid = true;
  light.ambient_intensity = static_cast<float>(std::max(ambient_intensity, 0.0) / 1000.0);
  light.color = color_temperature_to_rgb(static_cast<float>(color_temperature_kelvin));
  return light;
}

glm::vec3 color_temperature_to_rgb(float kelvin) {
  const float t = std::clamp(kelvin, 1000.0f, 40000.0f) / 100.0f;
  const float r = t <= 66.0f ? 1.0f : 1.29293618f * std::pow(t - 60.0f, -0.1332047592f);
  const float g = t <= 66.0f ? 0.39008157f * std::log(t) - 0.63184144f
                             : 1.12989086f * std::pow(t - 60.0f, -0.0755148492f);
  const float b =
      t >= 66.0f ? 1.0f : (t <= 19.0f ? 0.0f : 0.54320678f * std::log(t - 10.0f) - 1.19625408f);
  glm::vec3 c = glm::clamp(glm::vec3(r, g, b), 0.0f, 1.0f);
  c = glm::pow(c, glm::vec3(2.2f));  // the fit is in display (sRGB-like) values
  return c / std::max({c.x, c.y, c.z, 1e-6f});
}

int rotation_from_image_axis(glm::vec2 image_x_in_view) {
  const float len = glm::length(image_x_in_view);
  if (!(len > 0.0f)) return -1;
  const glm::vec2 d = image_x_in_view / len;
  constexpr float nearly_one = 0.99f;
  if (d.x > nearly_one) return 0;
  if (d.y > nearly_one) return 90;
  if (d.x < -nearly_one) return 180;
  if (d.y < -nearly_one) return 270;
  return -1;
}

}  // namespace posable::ar
