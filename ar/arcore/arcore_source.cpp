#include <ar/arcore_source.h>
#include <arcore_c_api.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace posable::ar {
namespace {

glm::mat4 pose_matrix(const ArSession* session, const ArPose* pose) {
  float m[16];
  ArPose_getMatrix(session, pose, m);  // column-major, camera/plane-to-world
  glm::mat4 out;
  for (int c = 0; c < 4; ++c)
    out[c] = glm::vec4(m[4 * c], m[4 * c + 1], m[4 * c + 2], m[4 * c + 3]);
  return out;
}

// The CPU image is AIMAGE_FORMAT_YUV_420_888: a Y plane and U, V planes with their own row and
// pixel strides (interleaved or planar, depending on the device).
CpuImage to_rgba(const ArSession* session, const ArImage* image) {
  CpuImage out;
  int32_t w = 0;
  int32_t h = 0;
  ArImage_getWidth(session, image, &w);
  ArImage_getHeight(session, image, &h);
  const uint8_t* plane[3] = {};
  int32_t length = 0;
  int32_t row_stride[3] = {};
  int32_t pixel_stride[3] = {1, 1, 1};
  for (int32_t i = 0; i < 3; ++i) {
    ArImage_getPlaneData(session, image, i, &plane[i], &length);
    ArImage_getPlaneRowStride(session, image, i, &row_stride[i]);
    ArImage_getPlanePixelStride(session, image, i, &pixel_stride[i]);
  }
  auto pixels = std::make_shared<std::vector<std::uint8_t>>(static_cast<std::size_t>(w) * h * 4);
  for (int32_t y = 0; y < h; ++y) {
    std::uint8_t* row = pixels->data() + static_cast<std::size_t>(y) * w * 4;
    for (int32_t x = 0; x < w; ++x) {
      const float yy = plane[0][y * row_stride[0] + x];
      const float u = plane[1][(y / 2) * row_stride[1] + (x / 2) * pixel_stride[1]] - 128.0f;
      const float v = plane[2][(y / 2) * row_stride[2] + (x / 2) * pixel_stride[2]] - 128.0f;
      row[4 * x + 0] = static_cast<std::uint8_t>(std::clamp(yy + 1.402f * v, 0.0f, 255.0f));
      row[4 * x + 1] =
          static_cast<std::uint8_t>(std::clamp(yy - 0.344136f * u - 0.714136f * v, 0.0f, 255.0f));
      row[4 * x + 2] = static_cast<std::uint8_t>(std::clamp(yy + 1.772f * u, 0.0f, 255.0f));
      row[4 * x + 3] = 255;
    }
  }
  out.format = PixelFormat::Rgba8;
  out.width = w;
  out.height = h;
  out.stride = w * 4;
  out.pixels = std::move(pixels);
  return out;
}

}  // namespace

struct ArcoreSource::Impl {
  ArSession* session = nullptr;
  ArFrame* frame = nullptr;
  bool cpu_image = true;
  bool ever_tracked = false;
  int64_t last_timestamp = -1;
  std::int64_t index = 0;
};

std::unique_ptr<ArcoreSource> ArcoreSource::create(ArSession_* session, bool cpu_image) {
  auto impl = std::make_unique<Impl>();
  impl->session = session;
  impl->cpu_image = cpu_image;
  ArFrame_create(session, &impl->frame);
  return std::unique_ptr<ArcoreSource>(new ArcoreSource(std::move(impl)));
}

ArcoreSource::ArcoreSource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

ArcoreSource::~ArcoreSource() {
  if (impl_->frame != nullptr) ArFrame_destroy(impl_->frame);
}

SourceInfo ArcoreSource::info() const {
  SourceInfo info;
  info.name = "ARCore";
  info.live = true;
  return info;
}

Update ArcoreSource::update(CameraFrame& out) {
  Impl& m = *impl_;
  ArSession* s = m.session;
  if (ArSession_update(s, m.frame) != AR_SUCCESS) {
    return {FrameStatus::Failed, "ARCore: ArSession_update failed"};
  }
  int64_t ns = 0;
  ArFrame_getTimestamp(s, m.frame, &ns);
  if (ns == m.last_timestamp) return {FrameStatus::Waiting, {}};
  m.last_timestamp = ns;

  out.index = m.index++;
  out.timestamp = static_cast<double>(ns) * 1e-9;

  ArCamera* camera = nullptr;
  ArFrame_acquireCamera(s, m.frame, &camera);
  // Intrinsics of the CPU image (not of the GPU texture, which may differ in size).
  ArCameraIntrinsics* k = nullptr;
  ArCameraIntrinsics_create(s, &k);
  ArCamera_getImageIntrinsics(s, camera, k);
  float fx = 0, fy = 0, cx = 0, cy = 0;
  int32_t w = 0, h = 0;
  ArCameraIntrinsics_getFocalLength(s, k, &fx, &fy);
  ArCameraIntrinsics_getPrincipalPoint(s, k, &cx, &cy);
  ArCameraIntrinsics_getImageDimensions(s, k, &w, &h);
  ArCameraIntrinsics_destroy(k);
  out.intrinsics = {fx, fy, cx, cy, w, h};

  // The sensor-aligned pose (not the display-oriented one): camera-to-world, GL camera axes,
  // +Y-up world in metres, matching the image the intrinsics describe.
  ArPose* pose = nullptr;
  ArPose_create(s, nullptr, &pose);
  ArCamera_getPose(s, camera, pose);
  out.camera_to_world = pose_matrix(s, pose);
  ArPose_destroy(pose);

  ArTrackingState state = AR_TRACKING_STATE_STOPPED;
  ArCamera_getTrackingState(s, camera, &state);
  ArTrackingFailureReason failure = AR_TRACKING_FAILURE_REASON_NONE;
  ArCamera_getTrackingFailureReason(s, camera, &failure);
  ArCamera_release(camera);
  if (state == AR_TRACKING_STATE_TRACKING) {
    out.tracking = {TrackingState::Normal, TrackingReason::None};
    m.ever_tracked = true;
  } else if (state == AR_TRACKING_STATE_PAUSED) {
    TrackingReason reason =
        m.ever_tracked ? TrackingReason::Relocalizing : TrackingReason::Initializing;
    if (failure == AR_TRACKING_FAILURE_REASON_EXCESSIVE_MOTION)
      reason = TrackingReason::ExcessiveMotion;
    if (failure == AR_TRACKING_FAILURE_REASON_INSUFFICIENT_FEATURES ||
        failure == AR_TRACKING_FAILURE_REASON_INSUFFICIENT_LIGHT) {
      reason = TrackingReason::InsufficientFeatures;
    }
    out.tracking = {TrackingState::Limited, reason};
  } else {
    out.tracking = {TrackingState::NotAvailable, TrackingReason::None};
  }

  out.image = {};
  if (m.cpu_image) {
    ArImage* image = nullptr;
    if (ArFrame_acquireCameraImage(s, m.frame, &image) == AR_SUCCESS) {
      out.image = to_rgba(s, image);
      ArImage_release(image);
    }
  }

  out.light = {};
  ArLightEstimate* light = nullptr;
  ArLightEstimate_create(s, &light);
  ArFrame_getLightEstimate(s, m.frame, light);
  ArLightEstimateState light_state = AR_LIGHT_ESTIMATE_STATE_NOT_VALID;
  ArLightEstimate_getState(s, light, &light_state);
  if (light_state == AR_LIGHT_ESTIMATE_STATE_VALID) {
    float rgba[4] = {1, 1, 1, 1};
    float intensity = 0.5f;
    ArLightEstimate_getColorCorrection(s, light, rgba);
    ArLightEstimate_getPixelIntensity(s, light, &intensity);
    const float top = std::max({rgba[0], rgba[1], rgba[2], 1e-6f});
    out.light.valid = true;
    out.light.ambient_intensity = intensity / 0.5f;
    out.light.color = glm::vec3(rgba[0], rgba[1], rgba[2]) / top;
  }
  ArLightEstimate_destroy(light);

  out.planes.clear();
  ArTrackableList* list = nullptr;
  ArTrackableList_create(s, &list);
  ArSession_getAllTrackables(s, AR_TRACKABLE_PLANE, list);
  int32_t count = 0;
  ArTrackableList_getSize(s, list, &count);
  for (int32_t i = 0; i < count; ++i) {
    ArTrackable* trackable = nullptr;
    ArTrackableList_acquireItem(s, list, i, &trackable);
    ArPlane* plane = ArAsPlane(trackable);
    ArTrackingState plane_state = AR_TRACKING_STATE_STOPPED;
    ArTrackable_getTrackingState(s, trackable, &plane_state);
    ArPlane* subsumed_by = nullptr;
    ArPlane_acquireSubsumedBy(s, plane, &subsumed_by);
    if (plane_state == AR_TRACKING_STATE_TRACKING && subsumed_by == nullptr) {
      Plane p;
      p.id = static_cast<int>(reinterpret_cast<std::uintptr_t>(trackable) & 0x7fffffff);
      ArPose* centre = nullptr;
      ArPose_create(s, nullptr, &centre);
      ArPlane_getCenterPose(s, plane, centre);
      p.center_to_world = pose_matrix(s, centre);
      ArPose_destroy(centre);
      ArPlane_getExtentX(s, plane, &p.extent.x);
      ArPlane_getExtentZ(s, plane, &p.extent.y);
      out.planes.push_back(p);
    }
    if (subsumed_by != nullptr) ArTrackable_release(ArAsTrackable(subsumed_by));
    ArTrackable_release(trackable);
  }
  ArTrackableList_destroy(list);
  return {FrameStatus::NewFrame, {}};
}

}  // namespace posable::ar
