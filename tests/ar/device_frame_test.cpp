#include <ar/device_frame.h>
#include <gtest/gtest.h>

#include <vector>

namespace posable::ar {
namespace {

glm::mat4 at(float x) {
  glm::mat4 m(1.0f);
  m[3] = glm::vec4(x, 1.5f, 0.0f, 1.0f);
  return m;
}

DeviceFrame frame(double t, TrackingState state, glm::mat4 pose = at(0.0f)) {
  DeviceFrame f;
  f.timestamp = t;
  f.camera_to_world = pose;
  f.state = state;
  f.intrinsics = {500, 500, 319.5f, 239.5f, 640, 480};
  return f;
}

TEST(DeviceFrame, KeepsTheLastPoseAndInfersTheReasonTheDeviceLeftOut) {
  FrameAssembler a(ImageDelivery::None);
  CameraFrame out;
  // Limited without a reason before any tracking: initializing, identity pose.
  DeviceFrame f0 = frame(0.0, TrackingState::Limited, at(9.0f));
  f0.pose_valid = false;
  ASSERT_EQ(a.assemble(f0, out).status, FrameStatus::NewFrame);
  EXPECT_EQ(out.index, 0);
  EXPECT_EQ(out.tracking.reason, TrackingReason::Initializing);
  EXPECT_EQ(out.camera_to_world, glm::mat4(1.0f));

  a.assemble(frame(0.1, TrackingState::Normal, at(1.0f)), out);
  EXPECT_EQ(out.index, 1);
  EXPECT_EQ(out.tracking.state, TrackingState::Normal);
  EXPECT_EQ(out.tracking.reason, TrackingReason::None);
  EXPECT_EQ(out.camera_to_world, at(1.0f));

  // Limited without a reason after tracking: relocalizing, the last good pose kept.
  DeviceFrame f2 = frame(0.2, TrackingState::Limited, at(5.0f));
  f2.pose_valid = false;
  a.assemble(f2, out);
  EXPECT_EQ(out.tracking.reason, TrackingReason::Relocalizing);
  EXPECT_EQ(out.camera_to_world, at(1.0f));

  // A reason the device gives is kept; a limited pose the device vouches for is used.
  DeviceFrame f3 = frame(0.3, TrackingState::Limited, at(2.0f));
  f3.reason = TrackingReason::ExcessiveMotion;
  a.assemble(f3, out);
  EXPECT_EQ(out.tracking.reason, TrackingReason::ExcessiveMotion);
  EXPECT_EQ(out.camera_to_world, at(2.0f));

  a.assemble(frame(0.4, TrackingState::NotAvailable, at(7.0f)), out);
  EXPECT_EQ(out.tracking.state, TrackingState::NotAvailable);
  EXPECT_EQ(out.tracking.reason, TrackingReason::None);
  EXPECT_EQ(out.camera_to_world, at(2.0f));
  EXPECT_DOUBLE_EQ(out.timestamp, 0.4);
  EXPECT_EQ(out.intrinsics.width, 640);
}

TEST(DeviceFrame, PlaneIdsStayWithTheirPlanesInWhateverOrderTheyCome) {
  FrameAssembler a(ImageDelivery::None);
  CameraFrame out;
  const PlaneKey k1{0, 0x7f001000}, k2{0, 0x7f002000}, k3{0xabcdef, 0x1};
  DeviceFrame f = frame(0.0, TrackingState::Normal);
  f.planes = {{k2, at(2.0f), {1, 2}}, {k1, at(1.0f), {3, 4}}};
  a.assemble(f, out);
  ASSERT_EQ(out.planes.size(), 2u);
  EXPECT_EQ(out.planes[0].id, 0);
  EXPECT_EQ(out.planes[1].id, 1);
  EXPECT_EQ(out.planes[0].extent, glm::vec2(1, 2));
  EXPECT_EQ(out.planes[1].center_to_world, at(1.0f));

  f.timestamp = 0.1;
  f.planes = {{k3, at(3.0f), {1, 1}}, {k1, at(1.5f), {3, 5}}};  // k2 merged away, k3 new
  a.assemble(f, out);
  ASSERT_EQ(out.planes.size(), 2u);
  EXPECT_EQ(out.planes[0].id, 2);
  EXPECT_EQ(out.planes[1].id, 1);
  EXPECT_EQ(a.plane_id(k2), 0);
  EXPECT_EQ(a.plane_id(PlaneKey{1, 1}), -1);
}

TEST(DeviceFrame, DeliversTheImageAsAskedAndReportsBadPlanes) {
  std::vector<std::uint8_t> y(4 * 2, 128), uv(4, 128);
  DeviceFrame f = frame(0.0, TrackingState::Normal);
  f.image.width = 4;
  f.image.height = 2;
  f.image.y = {y.data(), 4, 2, 4, 1};
  f.image.cb = {uv.data(), 2, 1, 4, 2};
  f.image.cr = {uv.data() + 1, 2, 1, 4, 2};

  CameraFrame out;
  FrameAssembler rgba(ImageDelivery::Rgba);
  ASSERT_EQ(rgba.assemble(f, out).status, FrameStatus::NewFrame);
  EXPECT_EQ(out.image.width, 4);
  EXPECT_EQ(out.image.data()[0], 128);
  EXPECT_TRUE(out.yuv.empty());

  FrameAssembler yuv(ImageDelivery::Yuv);
  yuv.assemble(f, out);
  EXPECT_TRUE(out.image.empty());
  EXPECT_EQ(out.yuv.y.data, y.data());  // the device's planes, not a copy

  FrameAssembler none(ImageDelivery::None);
  none.assemble(f, out);
  EXPECT_TRUE(out.image.empty());
  EXPECT_TRUE(out.yuv.empty());

  f.image.cb.row_stride = 1;
  const Update u = rgba.assemble(f, out);
  EXPECT_EQ(u.status, FrameStatus::Failed);
  EXPECT_NE(u.message.find("Cb plane"), std::string::npos) << u.message;
  EXPECT_EQ(out.tracking.state, TrackingState::Normal);  // the rest of the frame is there
  EXPECT_TRUE(out.image.empty());
}

TEST(DeviceFrame, LightFromEitherDeviceIsNormalized) {
  const float correction[4] = {0.9f, 1.8f, 1.2f, 0.4f};
  const LightEstimate core = light_from_arcore(0.25f, correction);
  EXPECT_TRUE(core.valid);
  EXPECT_FLOAT_EQ(core.ambient_intensity, 0.5f);
  EXPECT_NEAR(core.color.x, 0.5f, 1e-6f);
  EXPECT_NEAR(core.color.y, 1.0f, 1e-6f);
  EXPECT_NEAR(core.color.z, 2.0f / 3.0f, 1e-6f);

  const LightEstimate kit = light_from_arkit(1500.0, 6600.0);
  EXPECT_FLOAT_EQ(kit.ambient_intensity, 1.5f);
  EXPECT_NEAR(kit.color.x, 1.0f, 1e-3f);
  EXPECT_NEAR(kit.color.y, 1.0f, 1e-3f);
  EXPECT_NEAR(kit.color.z, 1.0f, 1e-3f);
  const glm::vec3 warm = color_temperature_to_rgb(2700.0f);
  EXPECT_FLOAT_EQ(warm.x, 1.0f);
  EXPECT_LT(warm.z, 0.3f);
  const glm::vec3 cool = color_temperature_to_rgb(12000.0f);
  EXPECT_FLOAT_EQ(cool.z, 1.0f);
  EXPECT_LT(cool.x, 0.8f);
}

TEST(DeviceFrame, RotationComesFromWhereTheImageAxisPoints) {
  EXPECT_EQ(rotation_from_image_axis({0.4f, 0.0f}), 0);
  EXPECT_EQ(rotation_from_image_axis({0.0f, 1.3f}), 90);
  EXPECT_EQ(rotation_from_image_axis({-2.0f, 0.01f}), 180);
  EXPECT_EQ(rotation_from_image_axis({0.0f, -0.7f}), 270);
  EXPECT_EQ(rotation_from_image_axis({1.0f, 1.0f}), -1);
  EXPECT_EQ(rotation_from_image_axis({0.0f, 0.0f}), -1);
}

}  // namespace
}  // namespace posable::ar
