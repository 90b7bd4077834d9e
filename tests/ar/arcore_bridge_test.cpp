// The ARCore bridge (ar/arcore) driven through the fake ARCore C API (tests/sdk/arcore) as the
// Android app drives it: availability and install, session and configuration, pause and resume,
// and what each frame hands the app.
#include <ar/arcore_session.h>
#include <ar/arcore_source.h>
#include <ar/hit_test.h>
#include <ar/yuv.h>
#include <fake_arcore.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <vector>

namespace posable::ar {
namespace {

namespace fa = fake_arcore;

constexpr std::int64_t start_ns = 5'000'000'000;
constexpr std::int64_t frame_ns = 33'333'333;

// A camera above the origin looking straight down (-Y), the image's up along world -Z.
glm::mat4 looking_down(float height, float x = 0.0f) {
  glm::mat4 m(1.0f);
  m[1] = glm::vec4(0, 0, -1, 0);
  m[2] = glm::vec4(0, 1, 0, 0);
  m[3] = glm::vec4(x, height, 0, 1);
  return m;
}

std::shared_ptr<const std::vector<std::uint8_t>> gradient(int w, int h, int seed) {
  auto px = std::make_shared<std::vector<std::uint8_t>>(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = px->data() + 4 * (static_cast<std::size_t>(y) * w + x);
      p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
      p[2] = static_cast<std::uint8_t>((seed * 40) & 0xff);
      p[3] = 255;
    }
  }
  return px;
}

fa::Plane table(int id, float height, glm::vec2 extent) {
  fa::Plane p;
  p.id = id;
  p.center_to_world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, height, 0.0f));
  p.extent = extent;
  return p;
}

// A 160x120 CPU image, a 640x480 texture of the same field of view, `count` frames.
fa::Device device(int count) {
  fa::Device d;
  d.image = {150.0f, 150.0f, 79.5f, 59.5f, 160, 120};
  d.texture = {600.0f, 600.0f, 319.5f, 239.5f, 640, 480};
  for (int i = 0; i < count; ++i) {
    fa::Frame f;
    f.timestamp_ns = start_ns + i * frame_ns;
    f.camera_to_world = looking_down(1.5f, 0.01f * static_cast<float>(i));
    f.planes = {table(11, 0.0f, {2.0f, 1.0f})};
    f.rgba = gradient(d.image.width, d.image.height, i);
    d.frames.push_back(f);
  }
  return d;
}

// A resumed session with a texture, and the bridge on it.
struct Running {
  std::unique_ptr<ArcoreSession> session;
  std::unique_ptr<ArcoreSource> source;

  explicit Running(ImageDelivery delivery = ImageDelivery::Rgba, ArcoreConfig config = {}) {
    auto s = ArcoreSession::create(nullptr, nullptr, config);
    EXPECT_TRUE(s.ok()) << s.message();
    session = std::move(s.value());
    EXPECT_TRUE(session->resume().ok());
    session->set_camera_texture(7);
    session->set_display_geometry(0, 640, 480);
    source = ArcoreSource::create(session->handle(), delivery);
  }
  // The next NewFrame, skipping the camera's start-up updates.
  Update next(CameraFrame& frame) {
    for (int i = 0; i < 4; ++i) {
      Update u = source->update(frame);
      if (u.status != FrameStatus::Waiting) return u;
    }
    return {FrameStatus::Waiting, {}};
  }
};

void expect_everything_released() {
  const fa::Observed& o = fa::observed();
  EXPECT_EQ(o.sessions_open, 0);
  EXPECT_EQ(o.images_held, 0);
  EXPECT_EQ(o.trackables_held, 0);
  EXPECT_EQ(o.cameras_held, 0);
  EXPECT_EQ(o.objects_open, 0);
}

TEST(ArcoreBridge, AvailabilityWaitsForTheCheckThenInstallsThroughThePlayStore) {
  fa::Device d = device(1);
  d.availability = AR_AVAILABILITY_SUPPORTED_NOT_INSTALLED;
  d.checks_before_known = 2;
  fa::install(d);
  EXPECT_EQ(arcore_availability(nullptr, nullptr), ArcoreAvailability::Checking);
  EXPECT_EQ(arcore_availability(nullptr, nullptr), ArcoreAvailability::Checking);
  EXPECT_EQ(arcore_availability(nullptr, nullptr), ArcoreAvailability::NeedsInstall);
  EXPECT_FALSE(ArcoreSession::create(nullptr, nullptr).ok());  // not before installing

  auto first = request_arcore_install(nullptr, nullptr, true);
  ASSERT_TRUE(first.ok()) << first.message();
  EXPECT_EQ(first.value(), ArcoreInstall::Requested);
  // The activity resumes after the install screen: ask again, not as a new request.
  auto second = request_arcore_install(nullptr, nullptr, false);
  ASSERT_TRUE(second.ok()) << second.message();
  EXPECT_EQ(second.value(), ArcoreInstall::Installed);
  EXPECT_EQ(arcore_availability(nullptr, nullptr), ArcoreAvailability::Supported);
  EXPECT_TRUE(ArcoreSession::create(nullptr, nullptr).ok());
  expect_everything_released();
}

TEST(ArcoreBridge, DeclinedInstallsAndUnsupportedDevicesSaySo) {
  fa::Device d = device(1);
  d.availability = AR_AVAILABILITY_SUPPORTED_APK_TOO_OLD;
  d.user_declines_install = true;
  fa::install(d);
  EXPECT_EQ(arcore_availability(nullptr, nullptr), ArcoreAvailability::NeedsInstall);
  EXPECT_EQ(request_arcore_install(nullptr, nullptr, true).value(), ArcoreInstall::Requested);
  const auto declined = request_arcore_install(nullptr, nullptr, false);
  ASSERT_FALSE(declined.ok());
  EXPECT_NE(declined.message().find("was not installed"), std::string::npos) << declined.message();
  const auto old = ArcoreSession::create(nullptr, nullptr);
  ASSERT_FALSE(old.ok());
  EXPECT_NE(old.message().find("too old"), std::string::npos) << old.message();

  d.availability = AR_AVAILABILITY_UNSUPPORTED_DEVICE_NOT_CAPABLE;
  fa::install(d);
  EXPECT_EQ(arcore_availability(nullptr, nullptr), ArcoreAvailability::Unsupported);
  const auto install = request_arcore_install(nullptr, nullptr, true);
  ASSERT_FALSE(install.ok());
  EXPECT_NE(install.message().find("does not support ARCore"), std::string::npos);

  d.availability = AR_AVAILABILITY_UNKNOWN_TIMED_OUT;
  fa::install(d);
  EXPECT_EQ(arcore_availability(nullptr, nullptr), ArcoreAvailability::Unknown);
  EXPECT_STREQ(to_string(ArcoreAvailability::NeedsInstall), "needs_install");
}

TEST(ArcoreBridge, SessionIsConfiguredForPlanesLightAndTheLatestImage) {
  fa::install(device(1));
  {
    auto s = ArcoreSession::create(nullptr, nullptr);
    ASSERT_TRUE(s.ok());
    const fa::Observed& o = fa::observed();
    EXPECT_TRUE(o.configured);
    EXPECT_EQ(o.plane_finding, AR_PLANE_FINDING_MODE_HORIZONTAL);
    EXPECT_EQ(o.light_estimation, AR_LIGHT_ESTIMATION_MODE_AMBIENT_INTENSITY);
    EXPECT_EQ(o.update_mode, AR_UPDATE_MODE_LATEST_CAMERA_IMAGE);
    EXPECT_EQ(o.focus_mode, AR_FOCUS_MODE_AUTO);
    EXPECT_FALSE(s.value()->running());
    s.value()->set_display_geometry(1, 1080, 2340);
    s.value()->set_camera_texture(42);
    EXPECT_EQ(o.display_rotation, 1);
    EXPECT_EQ(o.view_width, 1080);
    EXPECT_EQ(o.view_height, 2340);
    EXPECT_EQ(o.texture_name, 42u);
  }
  auto off = ArcoreSession::create(nullptr, nullptr, {false, false});
  ASSERT_TRUE(off.ok());
  EXPECT_EQ(fa::observed().plane_finding, AR_PLANE_FINDING_MODE_DISABLED);
  EXPECT_EQ(fa::observed().light_estimation, AR_LIGHT_ESTIMATION_MODE_DISABLED);
}

TEST(ArcoreBridge, PermissionAndBusyCameraFailuresNameTheProblem) {
  fa::Device d = device(1);
  d.camera_permission = false;
  fa::install(d);
  const auto denied = ArcoreSession::create(nullptr, nullptr);
  ASSERT_FALSE(denied.ok());
  EXPECT_NE(denied.message().find("camera permission"), std::string::npos) << denied.message();

  d.camera_permission = true;
  d.camera_in_use = true;
  fa::install(d);
  auto s = ArcoreSession::create(nullptr, nullptr);
  ASSERT_TRUE(s.ok());
  const Status resumed = s.value()->resume();
  ASSERT_FALSE(resumed.ok());
  EXPECT_NE(resumed.message().find("in use by another app"), std::string::npos);
  EXPECT_FALSE(s.value()->running());
}

TEST(ArcoreBridge, WaitsWhilePausedOrStartingAndFailsWithoutATexture) {
  fa::install(device(3));
  {
    auto s = ArcoreSession::create(nullptr, nullptr);
    ASSERT_TRUE(s.ok());
    auto source = ArcoreSource::create(s.value()->handle());
    CameraFrame frame;
    EXPECT_EQ(source->update(frame).status, FrameStatus::Waiting);  // not resumed yet
    ASSERT_TRUE(s.value()->resume().ok());
    const Update no_texture = source->update(frame);
    EXPECT_EQ(no_texture.status, FrameStatus::Failed);
    EXPECT_NE(no_texture.message.find("camera texture"), std::string::npos);
    s.value()->set_camera_texture(3);
    EXPECT_EQ(source->update(frame).status, FrameStatus::Waiting);  // timestamp 0: starting
    ASSERT_EQ(source->update(frame).status, FrameStatus::NewFrame);
    EXPECT_EQ(frame.index, 0);
    EXPECT_DOUBLE_EQ(frame.timestamp, 5.0);

    ASSERT_TRUE(s.value()->pause().ok());
    EXPECT_EQ(source->update(frame).status, FrameStatus::Waiting);
    ASSERT_TRUE(s.value()->resume().ok());
    EXPECT_EQ(source->update(frame).status, FrameStatus::Waiting);  // the camera restarts
    ASSERT_EQ(source->update(frame).status, FrameStatus::NewFrame);
    EXPECT_EQ(frame.index, 1);
    ASSERT_EQ(source->update(frame).status, FrameStatus::NewFrame);
    EXPECT_EQ(frame.index, 2);
    // The recording is over: ARCore keeps handing the last frame, which is not new.
    EXPECT_EQ(source->update(frame).status, FrameStatus::Waiting);
    EXPECT_EQ(source->info().name, "ARCore");
    EXPECT_TRUE(source->info().live);
    EXPECT_EQ(source->info().intrinsics.width, 160);
  }
  expect_everything_released();
}

TEST(ArcoreBridge, PoseIntrinsicsAndImageAreThoseOfTheDeliveredImage) {
  fa::Device d = device(2);
  d.frames[1].camera_to_world =
      glm::rotate(looking_down(1.2f, 0.3f), 0.4f, glm::normalize(glm::vec3(1, 2, 3)));
  fa::install(d);
  {
    Running cpu(ImageDelivery::Rgba);
    CameraFrame frame;
    ASSERT_EQ(cpu.next(frame).status, FrameStatus::NewFrame);
    ASSERT_EQ(cpu.next(frame).status, FrameStatus::NewFrame);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        EXPECT_NEAR(frame.camera_to_world[c][r], d.frames[1].camera_to_world[c][r], 1e-5f);
      }
    }
    EXPECT_FLOAT_EQ(frame.intrinsics.fx, 150.0f);
    EXPECT_FLOAT_EQ(frame.intrinsics.cx, 79.5f);
    EXPECT_EQ(frame.intrinsics.width, 160);
    EXPECT_EQ(frame.intrinsics.height, 120);
    ASSERT_EQ(frame.image.width, 160);
    ASSERT_EQ(frame.image.height, 120);
    EXPECT_EQ(fa::observed().images_held, 0);  // converted and released at once
    // The YUV round trip keeps smooth colours to a few levels.
    const std::vector<std::uint8_t>& want = *d.frames[1].rgba;
    int worst = 0;
    for (std::size_t i = 0; i < want.size(); ++i) {
      worst = std::max(worst, std::abs(int{frame.image.data()[i]} - int{want[i]}));
    }
    EXPECT_LE(worst, 4);
  }
  fa::install(d);
  {
    Running gpu(ImageDelivery::None);
    CameraFrame frame;
    ASSERT_EQ(gpu.next(frame).status, FrameStatus::NewFrame);
    EXPECT_TRUE(frame.image.empty());
    EXPECT_TRUE(frame.yuv.empty());
    EXPECT_EQ(frame.intrinsics.width, 640);
    EXPECT_FLOAT_EQ(frame.intrinsics.fy, 600.0f);
    EXPECT_EQ(fa::observed().images_held, 0);  // never acquired
  }
  expect_everything_released();
}

TEST(ArcoreBridge, YuvDeliveryHandsOnArcoresPlanesAndReleasesThemWithTheFrame) {
  for (const fa::ChromaLayout layout :
       {fa::ChromaLayout::InterleavedVu, fa::ChromaLayout::InterleavedUv,
        fa::ChromaLayout::Planar}) {
    fa::Device d = device(3);
    d.layout = layout;
    d.row_padding = 16;
    fa::install(d);
    {
      Running yuv(ImageDelivery::Yuv);
      CameraFrame frame;
      ASSERT_EQ(yuv.next(frame).status, FrameStatus::NewFrame);
      ASSERT_FALSE(frame.yuv.empty());
      EXPECT_TRUE(frame.image.empty());
      EXPECT_EQ(frame.yuv.y.row_stride, 160 + 16);
      EXPECT_EQ(frame.yuv.cb.pixel_stride, layout == fa::ChromaLayout::Planar ? 1 : 2);
      EXPECT_EQ(frame.yuv.chroma_interleaved_cb_first(), layout == fa::ChromaLayout::InterleavedUv);
      EXPECT_EQ(fa::observed().images_held, 1);
      const CpuImage converted = yuv_to_rgba(frame.yuv);
      ASSERT_EQ(converted.width, 160);
      ASSERT_EQ(yuv.next(frame).status, FrameStatus::NewFrame);
      EXPECT_EQ(fa::observed().images_held, 1);  // the previous image went with its frame
      {
        const CameraFrame kept = frame;  // a copy handed to another thread keeps it alive
        ASSERT_EQ(yuv.next(frame).status, FrameStatus::NewFrame);
        EXPECT_EQ(fa::observed().images_held, 2);
      }
      EXPECT_EQ(fa::observed().images_held, 1);
      frame = {};
      EXPECT_EQ(fa::observed().images_held, 0);
    }
    expect_everything_released();
  }
}

TEST(ArcoreBridge, TrackingStatesAndFailureReasonsMapToTheProjects) {
  fa::Device d = device(9);
  const std::pair<ArTrackingState, ArTrackingFailureReason> sequence[] = {
      {AR_TRACKING_STATE_PAUSED, AR_TRACKING_FAILURE_REASON_NONE},
      {AR_TRACKING_STATE_TRACKING, AR_TRACKING_FAILURE_REASON_NONE},
      {AR_TRACKING_STATE_PAUSED, AR_TRACKING_FAILURE_REASON_EXCESSIVE_MOTION},
      {AR_TRACKING_STATE_PAUSED, AR_TRACKING_FAILURE_REASON_INSUFFICIENT_FEATURES},
      {AR_TRACKING_STATE_PAUSED, AR_TRACKING_FAILURE_REASON_INSUFFICIENT_LIGHT},
      {AR_TRACKING_STATE_PAUSED, AR_TRACKING_FAILURE_REASON_BAD_STATE},
      {AR_TRACKING_STATE_PAUSED, AR_TRACKING_FAILURE_REASON_CAMERA_UNAVAILABLE},
      {AR_TRACKING_STATE_PAUSED, AR_TRACKING_FAILURE_REASON_NONE},
      {AR_TRACKING_STATE_STOPPED, AR_TRACKING_FAILURE_REASON_NONE},
  };
  const Tracking want[] = {
      {TrackingState::Limited, TrackingReason::Initializing},
      {TrackingState::Normal, TrackingReason::None},
      {TrackingState::Limited, TrackingReason::ExcessiveMotion},
      {TrackingState::Limited, TrackingReason::InsufficientFeatures},
      {TrackingState::Limited, TrackingReason::InsufficientFeatures},
      {TrackingState::Limited, TrackingReason::Relocalizing},
      {TrackingState::Limited, TrackingReason::Relocalizing},
      {TrackingState::Limited, TrackingReason::Relocalizing},
      {TrackingState::NotAvailable, TrackingReason::None},
  };
  for (std::size_t i = 0; i < 9; ++i) {
    d.frames[i].tracking = sequence[i].first;
    d.frames[i].failure = sequence[i].second;
  }
  fa::install(d);
  Running r;
  CameraFrame frame;
  for (std::size_t i = 0; i < 9; ++i) {
    ASSERT_EQ(r.next(frame).status, FrameStatus::NewFrame);
    EXPECT_EQ(frame.tracking.state, want[i].state) << "frame " << i;
    EXPECT_EQ(frame.tracking.reason, want[i].reason) << "frame " << i;
    // ARCore's pose is only used while tracking; otherwise the last tracked one stays.
    const glm::mat4 expected = i == 0 ? glm::mat4(1.0f) : d.frames[1].camera_to_world;
    EXPECT_NEAR(frame.camera_to_world[3].x, expected[3].x, 1e-6f) << "frame " << i;
    EXPECT_NEAR(frame.camera_to_world[3].y, expected[3].y, 1e-6f) << "frame " << i;
  }
}

TEST(ArcoreBridge, PlanesKeepTheirIdsAndOnlyTrackedUnmergedHorizontalOnesAreHanded) {
  fa::Device d = device(3);
  fa::Plane wall = table(30, 1.0f, {1.0f, 1.0f});
  wall.vertical = true;
  fa::Plane lost = table(40, 0.2f, {0.3f, 0.3f});
  lost.state = AR_TRACKING_STATE_PAUSED;
  d.frames[0].planes = {table(10, 0.0f, {2, 1}), table(20, 0.7f, {0.5f, 0.4f}), wall};
  fa::Plane merged = table(20, 0.7f, {0.5f, 0.4f});
  merged.subsumed_by = 10;
  d.frames[1].planes = {merged, table(10, 0.0f, {2.5f, 1.5f}), lost};
  d.frames[2].planes = {table(50, 0.9f, {0.2f, 0.2f}), table(10, 0.0f, {3.0f, 2.0f})};
  fa::install(d);
  {
    Running r;
    CameraFrame frame;
    ASSERT_EQ(r.next(frame).status, FrameStatus::NewFrame);
    ASSERT_EQ(frame.planes.size(), 2u);  // the wall is vertical: not looked for
    const int floor_id = frame.planes[0].id;
    const int shelf_id = frame.planes[1].id;
    EXPECT_NE(floor_id, shelf_id);
    EXPECT_EQ(frame.planes[1].extent, glm::vec2(0.5f, 0.4f));
    EXPECT_NEAR(frame.planes[1].center_to_world[3].y, 0.7f, 1e-6f);

    ASSERT_EQ(r.next(frame).status, FrameStatus::NewFrame);
    ASSERT_EQ(frame.planes.size(), 1u);  // the shelf merged into the floor; one plane paused
    EXPECT_EQ(frame.planes[0].id, floor_id);
    EXPECT_EQ(frame.planes[0].extent, glm::vec2(2.5f, 1.5f));

    ASSERT_EQ(r.next(frame).status, FrameStatus::NewFrame);
    ASSERT_EQ(frame.planes.size(), 2u);
    EXPECT_EQ(frame.planes[1].id, floor_id);
    EXPECT_NE(frame.planes[0].id, floor_id);
    EXPECT_NE(frame.planes[0].id, shelf_id);
  }
  expect_everything_released();

  fa::install(d);
  Running none(ImageDelivery::Rgba, {false, true});
  CameraFrame frame;
  ASSERT_EQ(none.next(frame).status, FrameStatus::NewFrame);
  EXPECT_TRUE(frame.planes.empty());  // plane finding off
}

TEST(ArcoreBridge, LightEstimateIsNormalizedAndOnlyWhenValidAndAskedFor) {
  fa::Device d = device(2);
  d.frames[0].pixel_intensity = 0.3f;
  const float correction[4] = {0.8f, 1.0f, 0.6f, 0.3f};
  std::copy(correction, correction + 4, d.frames[0].color_correction);
  d.frames[1].light_valid = false;
  fa::install(d);
  {
    Running r;
    CameraFrame frame;
    ASSERT_EQ(r.next(frame).status, FrameStatus::NewFrame);
    EXPECT_TRUE(frame.light.valid);
    EXPECT_NEAR(frame.light.ambient_intensity, 0.6f, 1e-6f);
    EXPECT_NEAR(frame.light.color.x, 0.8f, 1e-6f);
    EXPECT_NEAR(frame.light.color.y, 1.0f, 1e-6f);
    EXPECT_NEAR(frame.light.color.z, 0.6f, 1e-6f);
    ASSERT_EQ(r.next(frame).status, FrameStatus::NewFrame);
    EXPECT_FALSE(frame.light.valid);
  }
  fa::install(d);
  Running off(ImageDelivery::Rgba, {true, false});
  CameraFrame frame;
  ASSERT_EQ(off.next(frame).status, FrameStatus::NewFrame);
  EXPECT_FALSE(frame.light.valid);
}

// For every display rotation, sensor orientation and view shape, the project's display
// transform with the bridge's rotation maps image pixels where ARCore's
// ArFrame_transformCoordinates2d (IMAGE_PIXELS or TEXTURE_TEXELS -> VIEW) puts them.
TEST(ArcoreBridge, DisplayTransformMatchesArcoresForEveryRotation) {
  for (const ImageDelivery delivery : {ImageDelivery::Rgba, ImageDelivery::None}) {
    for (const int sensor : {90, 270, 0}) {
      fa::Device d = device(40);
      d.sensor_orientation = sensor;
      fa::install(d);
      Running r(delivery);
      ArFrame* probe = nullptr;
      ArFrame_create(r.session->handle(), &probe);
      for (int rotation = 0; rotation < 4; ++rotation) {
        for (const glm::ivec2 view :
             {glm::ivec2(1080, 2340), glm::ivec2(2340, 1080), glm::ivec2(900, 900)}) {
          SCOPED_TRACE(testing::Message() << "sensor " << sensor << " rotation " << rotation
                                          << " view " << view.x << "x" << view.y);
          r.session->set_display_geometry(rotation, view.x, view.y);
          CameraFrame frame;
          ASSERT_EQ(r.next(frame).status, FrameStatus::NewFrame);
          EXPECT_EQ(r.source->display_rotation(), fa::image_rotation(rotation));
          const glm::mat3 to_view =
              camera::image_to_view(frame.intrinsics, {view, r.source->display_rotation()});
          const float w = static_cast<float>(frame.intrinsics.width);
          const float h = static_cast<float>(frame.intrinsics.height);
          const std::vector<float> points = {0,        0,        w - 1,           0,
                                             0,        h - 1,    w - 1,           h - 1,
                                             w * 0.3f, h * 0.7f, w * 0.5f - 0.5f, h * 0.5f - 0.5f};
          std::vector<float> sdk(points.size());
          ArFrame_transformCoordinates2d(r.session->handle(), probe,
                                         delivery == ImageDelivery::None
                                             ? AR_COORDINATES_2D_TEXTURE_TEXELS
                                             : AR_COORDINATES_2D_IMAGE_PIXELS,
                                         static_cast<int32_t>(points.size() / 2), points.data(),
                                         AR_COORDINATES_2D_VIEW, sdk.data());
          for (std::size_t i = 0; i < points.size(); i += 2) {
            const glm::vec3 ours = to_view * glm::vec3(points[i], points[i + 1], 1.0f);
            EXPECT_NEAR(ours.x, sdk[i], 0.05f);
            EXPECT_NEAR(ours.y, sdk[i + 1], 0.05f);
          }
          // With the texture, the frame says where ARCore shows it: the view's corners (edges of
          // the corner pixels) mapped into the texture, where the display transform puts them.
          ASSERT_EQ(frame.texture_corners.has_value(), delivery == ImageDelivery::None);
          if (frame.texture_corners) {
            const glm::mat3 to_image = glm::inverse(to_view);
            const glm::vec2 v(view);
            const glm::vec2 corners[4] = {
                {-0.5f, v.y - 0.5f}, {v.x - 0.5f, v.y - 0.5f}, {-0.5f, -0.5f}, {v.x - 0.5f, -0.5f}};
            for (int i = 0; i < 4; ++i) {
              const glm::vec2 uv =
                  (glm::vec2(to_image * glm::vec3(corners[i], 1.0f)) + 0.5f) / glm::vec2(w, h);
              EXPECT_NEAR((*frame.texture_corners)[i].x, uv.x, 1e-4f) << "corner " << i;
              EXPECT_NEAR((*frame.texture_corners)[i].y, uv.y, 1e-4f) << "corner " << i;
            }
          }
        }
      }
      ArFrame_destroy(probe);
    }
  }
}

// ARCore's hit test through the bridge lands where the project's own plane hit test does, keeps
// the nearest plane and drops ARCore's near misses outside a plane's polygon.
TEST(ArcoreBridge, HitTestsAgreeWithTheProjectsOwnOnThePlanes) {
  fa::Device d = device(2);
  d.frames[1].camera_to_world = glm::rotate(looking_down(1.6f, 0.1f), 0.25f, glm::vec3(1, 0, 0));
  d.frames[1].planes = {table(1, 0.0f, {2.0f, 2.0f}), table(2, 0.75f, {0.6f, 0.4f})};
  fa::install(d);
  Running r;
  const glm::ivec2 view(1080, 1920);
  r.session->set_display_geometry(0, view.x, view.y);
  CameraFrame frame;
  ASSERT_EQ(r.next(frame).status, FrameStatus::NewFrame);
  ASSERT_EQ(r.next(frame).status, FrameStatus::NewFrame);
  const camera::DisplayTransform t{view, r.source->display_rotation()};
  int hits = 0;
  int table_hits = 0;
  for (int y = 0; y <= view.y; y += 160) {
    for (int x = 0; x <= view.x; x += 120) {
      const glm::vec2 p(static_cast<float>(x), static_cast<float>(y));
      const auto ours = hit_test(frame, t, p);
      const auto sdk = r.source->hit_test(p);
      ASSERT_EQ(ours.has_value(), sdk.has_value()) << x << "," << y;
      if (!ours) continue;
      ++hits;
      EXPECT_EQ(ours->plane_id, sdk->plane_id);
      EXPECT_NEAR(glm::distance(ours->position, sdk->position), 0.0f, 2e-3f);
      EXPECT_NEAR(ours->distance, sdk->distance, 2e-3f);
      EXPECT_NEAR(sdk->hit_to_world[1].y, 1.0f, 1e-5f);  // oriented as the plane
      if (sdk->plane_id == frame.planes[1].id) ++table_hits;
    }
  }
  EXPECT_GT(hits, 20);
  EXPECT_GT(table_hits, 0);

  fa::device().frames[1].tracking = AR_TRACKING_STATE_PAUSED;
  EXPECT_FALSE(r.source->hit_test({540, 960}).has_value());
}

}  // namespace
}  // namespace posable::ar
