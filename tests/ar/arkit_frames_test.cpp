// The C++ half of the ARKit bridge (ar/arkit/arkit_frames.h) on frame data as arkit_source.mm
// reads it from ARFrame.
#include <ar/arkit_frames.h>
#include <ar/hit_test.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <vector>

namespace posable::ar {
namespace {

std::array<float, 16> to_array(const glm::mat4& m) {
  std::array<float, 16> out{};
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r)
      out[static_cast<std::size_t>(c) * 4 + static_cast<std::size_t>(r)] = m[c][r];
  }
  return out;
}

ArkitFrameData sample(double t) {
  ArkitFrameData d;
  d.timestamp = t;
  d.camera_transform = to_array(glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, 1.4f, 0.3f)));
  // simd_float3x3 columns (fx, 0, 0), (0, fy, 0), (cx, cy, 1) for a 1920x1440 image.
  d.intrinsics = {1590.5f, 0, 0, 0, 1591.5f, 0, 955.25f, 718.75f, 1};
  d.image_width = 1920;
  d.image_height = 1440;
  d.tracking_state = ArkitTrackingState::Normal;
  return d;
}

TEST(ArkitFrames, IntrinsicsPoseAndTimestampComeFromTheCamera) {
  ArkitFrames frames(ImageDelivery::None);
  CameraFrame out;
  ASSERT_EQ(frames.push(sample(12.5), out).status, FrameStatus::NewFrame);
  EXPECT_DOUBLE_EQ(out.timestamp, 12.5);
  EXPECT_FLOAT_EQ(out.intrinsics.fx, 1590.5f);
  EXPECT_FLOAT_EQ(out.intrinsics.fy, 1591.5f);
  EXPECT_FLOAT_EQ(out.intrinsics.cx, 955.25f);
  EXPECT_FLOAT_EQ(out.intrinsics.cy, 718.75f);
  EXPECT_EQ(out.intrinsics.width, 1920);
  EXPECT_EQ(out.intrinsics.height, 1440);
  EXPECT_NEAR(out.camera_to_world[3].y, 1.4f, 1e-6f);
  // ARKit hands the same frame until the next camera image.
  EXPECT_FALSE(frames.is_new(12.5));
  EXPECT_EQ(frames.push(sample(12.5), out).status, FrameStatus::Waiting);
  ASSERT_EQ(frames.push(sample(12.5 + 1.0 / 60.0), out).status, FrameStatus::NewFrame);
  EXPECT_EQ(out.index, 1);
}

TEST(ArkitFrames, TrackingStatesAndReasonsMapOneToOne) {
  const std::pair<ArkitTrackingState, ArkitTrackingReason> in[] = {
      {ArkitTrackingState::Limited, ArkitTrackingReason::Initializing},
      {ArkitTrackingState::Normal, ArkitTrackingReason::None},
      {ArkitTrackingState::Limited, ArkitTrackingReason::ExcessiveMotion},
      {ArkitTrackingState::Limited, ArkitTrackingReason::InsufficientFeatures},
      {ArkitTrackingState::Limited, ArkitTrackingReason::Relocalizing},
      {ArkitTrackingState::NotAvailable, ArkitTrackingReason::None},
  };
  const Tracking want[] = {
      {TrackingState::Limited, TrackingReason::Initializing},
      {TrackingState::Normal, TrackingReason::None},
      {TrackingState::Limited, TrackingReason::ExcessiveMotion},
      {TrackingState::Limited, TrackingReason::InsufficientFeatures},
      {TrackingState::Limited, TrackingReason::Relocalizing},
      {TrackingState::NotAvailable, TrackingReason::None},
  };
  ArkitFrames frames(ImageDelivery::None);
  CameraFrame out;
  for (std::size_t i = 0; i < 6; ++i) {
    ArkitFrameData d = sample(static_cast<double>(i));
    d.tracking_state = in[i].first;
    d.tracking_reason = in[i].second;
    d.camera_transform = to_array(glm::translate(glm::mat4(1.0f), glm::vec3(float(i), 0, 0)));
    frames.push(d, out);
    EXPECT_EQ(out.tracking.state, want[i].state) << i;
    EXPECT_EQ(out.tracking.reason, want[i].reason) << i;
  }
  // Limited poses are ARKit's own; not-available keeps the last one (frame 4's).
  EXPECT_NEAR(out.camera_to_world[3].x, 4.0f, 1e-6f);
}

TEST(ArkitFrames, PlaneCentresLightAndAnchorIdsAreKept) {
  ArkitFrameData d = sample(1.0);
  ArkitPlaneAnchor a;
  for (std::size_t i = 0; i < 16; ++i) a.identifier[i] = static_cast<std::uint8_t>(i * 17);
  const glm::mat4 anchor = glm::rotate(
      glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0.0f, -1.0f)), 0.7f, glm::vec3(0, 1, 0));
  a.transform = to_array(anchor);
  a.center = {0.2f, 0.0f, -0.1f};
  a.extent = {1.2f, 0.0f, 0.8f};
  ArkitPlaneAnchor b = a;
  b.identifier[15] = 1;
  d.planes = {a, b};
  d.has_light = true;
  d.ambient_intensity = 800.0;
  d.ambient_color_temperature = 6600.0;
  ArkitFrames frames(ImageDelivery::None);
  CameraFrame out;
  frames.push(d, out);
  ASSERT_EQ(out.planes.size(), 2u);
  const glm::vec3 centre = glm::vec3(anchor * glm::vec4(0.2f, 0.0f, -0.1f, 1.0f));
  EXPECT_NEAR(glm::distance(glm::vec3(out.planes[0].center_to_world[3]), centre), 0.0f, 1e-6f);
  EXPECT_NEAR(out.planes[0].center_to_world[0].x, anchor[0].x, 1e-6f);
  EXPECT_EQ(out.planes[0].extent, glm::vec2(1.2f, 0.8f));
  EXPECT_NE(out.planes[0].id, out.planes[1].id);
  EXPECT_TRUE(out.light.valid);
  EXPECT_FLOAT_EQ(out.light.ambient_intensity, 0.8f);
  EXPECT_NEAR(out.light.color.z, 1.0f, 1e-3f);

  d.timestamp = 2.0;
  std::swap(d.planes[0], d.planes[1]);
  d.has_light = false;
  const int first = out.planes[0].id;
  frames.push(d, out);
  EXPECT_EQ(out.planes[1].id, first);
  EXPECT_FALSE(out.light.valid);
}

TEST(ArkitFrames, CapturedImagePlanesBecomeYuvOrRgba) {
  // A 4x2 bi-planar image with padded rows, video range: luma 16 (black) and 235 (white).
  std::vector<std::uint8_t> luma = {16, 16, 235, 235, 0, 0, 16, 16, 235, 235, 0, 0};
  std::vector<std::uint8_t> chroma = {128, 128, 128, 128, 9, 9};
  ArkitFrameData d = sample(1.0);
  d.image_width = 4;
  d.image_height = 2;
  ArkitCapturedImage image;
  image.luma = luma.data();
  image.luma_width = 4;
  image.luma_height = 2;
  image.luma_bytes_per_row = 6;
  image.chroma = chroma.data();
  image.chroma_width = 2;
  image.chroma_height = 1;
  image.chroma_bytes_per_row = 6;
  image.full_range = false;
  auto alive = std::make_shared<int>(1);
  image.owner = alive;
  d.image = image;

  ArkitFrames yuv(ImageDelivery::Yuv);
  CameraFrame out;
  ASSERT_EQ(yuv.push(d, out).status, FrameStatus::NewFrame);
  EXPECT_TRUE(out.yuv.chroma_interleaved_cb_first());
  EXPECT_EQ(out.yuv.range, YuvRange::Video);
  EXPECT_EQ(out.yuv.y.data, luma.data());
  // Held by the test, the captured image, the frame data and the frame: the buffer stays locked
  // for as long as a frame points into it.
  EXPECT_EQ(alive.use_count(), 4);

  ArkitFrames rgba(ImageDelivery::Rgba);
  ASSERT_EQ(rgba.push(d, out).status, FrameStatus::NewFrame);
  ASSERT_EQ(out.image.width, 4);
  EXPECT_EQ(out.image.data()[0], 0);
  EXPECT_EQ(out.image.data()[4 * 2], 255);
  EXPECT_EQ(out.image.data()[static_cast<std::size_t>(out.image.stride) + 4 * 3 + 1], 255);
}

TEST(ArkitFrames, EachInterfaceOrientationTurnsTheSensorImageUpright) {
  EXPECT_EQ(arkit_image_rotation(InterfaceOrientation::LandscapeRight), 0);
  EXPECT_EQ(arkit_image_rotation(InterfaceOrientation::Portrait), 90);
  EXPECT_EQ(arkit_image_rotation(InterfaceOrientation::LandscapeLeft), 180);
  EXPECT_EQ(arkit_image_rotation(InterfaceOrientation::PortraitUpsideDown), 270);
  EXPECT_EQ(arkit_image_rotation(InterfaceOrientation::Unknown), 90);
  // In portrait the sensor's top edge (the phone's left side when held upright) runs down the
  // view's right side: the image's top-left corner is at the view's top right.
  const camera::Intrinsics k{1590, 1590, 959.5f, 719.5f, 1920, 1440};
  const glm::mat3 to_view = camera::image_to_view(
      k, {{1170, 2532}, arkit_image_rotation(InterfaceOrientation::Portrait)});
  const glm::vec3 top_left = to_view * glm::vec3(-0.5f, -0.5f, 1.0f);
  EXPECT_GT(top_left.x, 1169.0f);
  EXPECT_LT(top_left.y, 0.0f);
}

}  // namespace
}  // namespace posable::ar
