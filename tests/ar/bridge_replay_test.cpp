// One recorded session three ways: through ReplaySource, through the ARCore bridge fed by the fake
// ARCore API, and through the ARKit bridge's C++ half fed by frame data as arkit_source.mm reads
// it. The frames the app receives must agree.
#include <ar/arcore_session.h>
#include <ar/arcore_source.h>
#include <ar/arkit_frames.h>
#include <ar/replay_source.h>
#include <fake_arcore.h>
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

namespace posable::ar {
namespace {

namespace fa = fake_arcore;

constexpr int frame_count = 45;
// ARCore's clock counts from boot; 0 means "no camera image yet".
constexpr double arcore_clock = 100.0;

std::vector<CameraFrame> replayed() {
  ReplayOptions options;
  options.real_time = false;
  auto source = ReplaySource::open(POSABLE_ASSETS "/sessions/aruco_chessboard", options);
  EXPECT_TRUE(source.ok()) << source.message();
  std::vector<CameraFrame> frames;
  if (!source) return frames;
  CameraFrame f;
  while (static_cast<int>(frames.size()) < frame_count &&
         source.value()->update(f).status == FrameStatus::NewFrame) {
    frames.push_back(f);
  }
  return frames;
}

std::shared_ptr<const std::vector<std::uint8_t>> tight_rgba(const CpuImage& image) {
  auto out = std::make_shared<std::vector<std::uint8_t>>();
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = image.data() + static_cast<std::ptrdiff_t>(y) * image.stride;
    out->insert(out->end(), row, row + image.width * 4);
  }
  return out;
}

// What ARCore would record of the same frames.
fa::Device arcore_recording(const std::vector<CameraFrame>& frames) {
  fa::Device d;
  const camera::Intrinsics& k = frames.front().intrinsics;
  d.image = {k.fx, k.fy, k.cx, k.cy, k.width, k.height};
  d.texture = {2 * k.fx, 2 * k.fy, 2 * k.cx + 0.5f, 2 * k.cy + 0.5f, 2 * k.width, 2 * k.height};
  d.row_padding = 32;
  for (const CameraFrame& c : frames) {
    fa::Frame f;
    f.timestamp_ns = std::llround((c.timestamp + arcore_clock) * 1e9);
    f.camera_to_world = c.camera_to_world;
    switch (c.tracking.state) {
      case TrackingState::Normal:
        f.tracking = AR_TRACKING_STATE_TRACKING;
        break;
      case TrackingState::Limited:
        f.tracking = AR_TRACKING_STATE_PAUSED;
        break;
      case TrackingState::NotAvailable:
        f.tracking = AR_TRACKING_STATE_STOPPED;
        break;
    }
    f.light_valid = c.light.valid;
    f.pixel_intensity = c.light.ambient_intensity * 0.5f;
    f.color_correction[0] = c.light.color.x;
    f.color_correction[1] = c.light.color.y;
    f.color_correction[2] = c.light.color.z;
    for (const Plane& p : c.planes) {
      fa::Plane q;
      q.id = 1000 + p.id;
      q.center_to_world = p.center_to_world;
      q.extent = p.extent;
      f.planes.push_back(q);
    }
    f.rgba = tight_rgba(c.image);
    d.frames.push_back(f);
  }
  return d;
}

// What arkit_source.mm would read of the same frames: NV12 full range, anchors offset from their
// centres, light as lumens and a colour temperature.
struct ArkitRecording {
  std::vector<ArkitFrameData> frames;
  std::vector<std::shared_ptr<std::vector<std::uint8_t>>> buffers;
};

std::array<float, 16> to_array(const glm::mat4& m) {
  std::array<float, 16> out{};
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) out[static_cast<std::size_t>(4 * c + r)] = m[c][r];
  }
  return out;
}

std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

ArkitRecording arkit_recording(const std::vector<CameraFrame>& frames) {
  ArkitRecording rec;
  for (const CameraFrame& c : frames) {
    ArkitFrameData d;
    d.timestamp = c.timestamp;
    d.camera_transform = to_array(c.camera_to_world);
    const camera::Intrinsics& k = c.intrinsics;
    d.intrinsics = {k.fx, 0, 0, 0, k.fy, 0, k.cx, k.cy, 1};
    d.image_width = static_cast<float>(k.width);
    d.image_height = static_cast<float>(k.height);
    switch (c.tracking.state) {
      case TrackingState::Normal:
        d.tracking_state = ArkitTrackingState::Normal;
        break;
      case TrackingState::Limited:
        d.tracking_state = ArkitTrackingState::Limited;
        d.tracking_reason = ArkitTrackingReason::Initializing;
        break;
      case TrackingState::NotAvailable:
        d.tracking_state = ArkitTrackingState::NotAvailable;
        break;
    }
    d.has_light = c.light.valid;
    d.ambient_intensity = c.light.ambient_intensity * 1000.0;
    d.ambient_color_temperature = 6600.0;
    for (const Plane& p : c.planes) {
      ArkitPlaneAnchor a;
      a.identifier[0] = static_cast<std::uint8_t>(p.id);
      a.center = {0.25f, 0.0f, -0.125f};
      a.transform = to_array(p.center_to_world *
                             glm::translate(glm::mat4(1.0f), glm::vec3(-0.25f, 0.0f, 0.125f)));
      a.extent = {p.extent.x, 0.0f, p.extent.y};
      d.planes.push_back(a);
    }
    // NV12, rows padded to 64 bytes as CoreVideo does.
    const int w = c.image.width;
    const int h = c.image.height;
    const int stride = (w + 63) / 64 * 64;
    auto buffer = std::make_shared<std::vector<std::uint8_t>>(
        static_cast<std::size_t>(stride) * (h + (h + 1) / 2), 0);
    auto rgb = [&](int x, int y) {
      const std::uint8_t* p =
          c.image.data() + static_cast<std::ptrdiff_t>(y) * c.image.stride + 4 * x;
      return glm::vec3(p[0], p[1], p[2]);
    };
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const glm::vec3 v = rgb(x, y);
        (*buffer)[static_cast<std::size_t>(y) * stride + x] =
            to_byte(0.299f * v.x + 0.587f * v.y + 0.114f * v.z);
      }
    }
    std::uint8_t* chroma = buffer->data() + static_cast<std::size_t>(stride) * h;
    for (int j = 0; j < (h + 1) / 2; ++j) {
      for (int i = 0; i < (w + 1) / 2; ++i) {
        const glm::vec3 v = (rgb(2 * i, 2 * j) + rgb(std::min(2 * i + 1, w - 1), 2 * j) +
                             rgb(2 * i, std::min(2 * j + 1, h - 1)) +
                             rgb(std::min(2 * i + 1, w - 1), std::min(2 * j + 1, h - 1))) /
                            4.0f;
        chroma[j * stride + 2 * i] =
            to_byte(128.0f - 0.168736f * v.x - 0.331264f * v.y + 0.5f * v.z);
        chroma[j * stride + 2 * i + 1] =
            to_byte(128.0f + 0.5f * v.x - 0.418688f * v.y - 0.081312f * v.z);
      }
    }
    ArkitCapturedImage image;
    image.luma = buffer->data();
    image.luma_width = w;
    image.luma_height = h;
    image.luma_bytes_per_row = stride;
    image.chroma = chroma;
    image.chroma_width = (w + 1) / 2;
    image.chroma_height = (h + 1) / 2;
    image.chroma_bytes_per_row = stride;
    image.owner = buffer;
    d.image = image;
    rec.frames.push_back(d);
    rec.buffers.push_back(buffer);
  }
  return rec;
}

float luma(const std::uint8_t* p) { return 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]; }

// Poses, intrinsics, tracking, light, planes (up to their ids' names) and the image (up to 4:2:0
// chroma subsampling) agree.
void expect_same(const CameraFrame& want, const CameraFrame& got, bool same_tint,
                 double clock = 0.0) {
  SCOPED_TRACE(testing::Message() << "frame " << want.index);
  EXPECT_EQ(got.index, want.index);
  EXPECT_NEAR(got.timestamp - clock, want.timestamp, 1e-8);
  EXPECT_EQ(got.intrinsics.width, want.intrinsics.width);
  EXPECT_EQ(got.intrinsics.height, want.intrinsics.height);
  EXPECT_FLOAT_EQ(got.intrinsics.fx, want.intrinsics.fx);
  EXPECT_FLOAT_EQ(got.intrinsics.fy, want.intrinsics.fy);
  EXPECT_FLOAT_EQ(got.intrinsics.cx, want.intrinsics.cx);
  EXPECT_FLOAT_EQ(got.intrinsics.cy, want.intrinsics.cy);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      EXPECT_NEAR(got.camera_to_world[c][r], want.camera_to_world[c][r], 2e-6f);
    }
  }
  EXPECT_EQ(got.tracking.state, want.tracking.state);
  EXPECT_EQ(got.tracking.reason, want.tracking.reason);
  EXPECT_EQ(got.light.valid, want.light.valid);
  EXPECT_NEAR(got.light.ambient_intensity, want.light.ambient_intensity, 1e-6f);
  if (same_tint) {
    EXPECT_NEAR(glm::distance(got.light.color, want.light.color), 0.0f, 1e-6f);
  }
  ASSERT_EQ(got.planes.size(), want.planes.size());
  for (std::size_t i = 0; i < want.planes.size(); ++i) {
    EXPECT_EQ(got.planes[i].extent, want.planes[i].extent);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        EXPECT_NEAR(got.planes[i].center_to_world[c][r], want.planes[i].center_to_world[c][r],
                    2e-6f);
      }
    }
  }
  ASSERT_EQ(got.image.width, want.image.width);
  ASSERT_EQ(got.image.height, want.image.height);
  double sum = 0.0;
  float worst_luma = 0.0f;
  for (int y = 0; y < want.image.height; ++y) {
    for (int x = 0; x < want.image.width; ++x) {
      const std::uint8_t* a = want.image.data() + y * want.image.stride + 4 * x;
      const std::uint8_t* b = got.image.data() + y * got.image.stride + 4 * x;
      worst_luma = std::max(worst_luma, std::abs(luma(a) - luma(b)));
      for (int ch = 0; ch < 3; ++ch) sum += std::abs(int{a[ch]} - int{b[ch]});
    }
  }
  EXPECT_LE(worst_luma, 2.5f);  // luma is carried at full resolution
  EXPECT_LE(sum / (3.0 * want.image.width * want.image.height), 2.0);
}

TEST(BridgeReplay, TheArcoreBridgeGivesTheReplayedFrames) {
  const std::vector<CameraFrame> want = replayed();
  ASSERT_EQ(static_cast<int>(want.size()), frame_count);
  fa::install(arcore_recording(want));
  auto session = ArcoreSession::create(nullptr, nullptr);
  ASSERT_TRUE(session.ok()) << session.message();
  ASSERT_TRUE(session.value()->resume().ok());
  session.value()->set_camera_texture(1);
  session.value()->set_display_geometry(1, want[0].intrinsics.width, want[0].intrinsics.height);
  auto source = ArcoreSource::create(session.value()->handle(), ImageDelivery::Rgba);
  CameraFrame got;
  std::size_t n = 0;
  for (int i = 0; i < 2 * frame_count && n < want.size(); ++i) {
    const Update u = source->update(got);
    if (u.status == FrameStatus::Waiting) continue;
    ASSERT_EQ(u.status, FrameStatus::NewFrame) << u.message;
    expect_same(want[n], got, true, arcore_clock);
    // Plane ids are the bridge's own but name the same planes throughout.
    for (std::size_t p = 0; p < got.planes.size(); ++p) {
      EXPECT_EQ(got.planes[p].id, static_cast<int>(p));
    }
    ++n;
  }
  EXPECT_EQ(n, want.size());
}

TEST(BridgeReplay, TheArkitBridgeGivesTheReplayedFrames) {
  const std::vector<CameraFrame> want = replayed();
  ASSERT_EQ(static_cast<int>(want.size()), frame_count);
  const ArkitRecording rec = arkit_recording(want);
  ArkitFrames frames(ImageDelivery::Rgba);
  CameraFrame got;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const Update u = frames.push(rec.frames[i], got);
    ASSERT_EQ(u.status, FrameStatus::NewFrame) << u.message;
    // ARKit gives light as a colour temperature: 6600 K is neutral, the replay's tint is not.
    expect_same(want[i], got, false);
    EXPECT_NEAR(glm::distance(got.light.color, glm::vec3(1.0f)), 0.0f, 1e-3f);
  }
}

}  // namespace
}  // namespace posable::ar
