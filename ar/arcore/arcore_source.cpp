#include <ar/arcore_source.h>
#include <arcore_c_api.h>

#include <cstdint>
#include <glm/gtc/type_ptr.hpp>
#include <string>

namespace posable::ar {
namespace {

glm::mat4 pose_matrix(const ArSession* session, const ArPose* pose) {
  float m[16];
  ArPose_getMatrix(session, pose, m);  // column-major
  return glm::make_mat4(m);
}

// Owns an ArPose for the length of a scope.
class ScopedPose {
 public:
  explicit ScopedPose(const ArSession* session) { ArPose_create(session, nullptr, &pose_); }
  ~ScopedPose() { ArPose_destroy(pose_); }
  ScopedPose(const ScopedPose&) = delete;
  ScopedPose& operator=(const ScopedPose&) = delete;
  [[nodiscard]] ArPose* get() const { return pose_; }

 private:
  ArPose* pose_ = nullptr;
};

PlaneKey key_of(const ArTrackable* trackable) {
  // ARCore hands out the same handle for a trackable for as long as it exists.
  return {0, static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(trackable))};
}

camera::Intrinsics read_intrinsics(const ArSession* s, const ArCamera* camera, bool texture) {
  ArCameraIntrinsics* k = nullptr;
  ArCameraIntrinsics_create(s, &k);
  if (texture) {
    ArCamera_getTextureIntrinsics(s, camera, k);
  } else {
    ArCamera_getImageIntrinsics(s, camera, k);
  }
  camera::Intrinsics out;
  std::int32_t w = 0;
  std::int32_t h = 0;
  ArCameraIntrinsics_getFocalLength(s, k, &out.fx, &out.fy);
  ArCameraIntrinsics_getPrincipalPoint(s, k, &out.cx, &out.cy);
  ArCameraIntrinsics_getImageDimensions(s, k, &w, &h);
  ArCameraIntrinsics_destroy(k);
  out.width = w;
  out.height = h;
  return out;
}

// The CPU image's planes as ARCore holds them; the ArImage is released with the last copy.
// Returns an empty image (and a message) when ARCore has none this frame or it is not YUV.
YuvImage read_image(ArSession* s, ArFrame* frame, std::string& message) {
  ArImage* raw = nullptr;
  const ArStatus status = ArFrame_acquireCameraImage(s, frame, &raw);
  if (status != AR_SUCCESS || raw == nullptr) {
    // NOT_YET_AVAILABLE is normal right after resume; the frame goes on without an image.
    if (status != AR_ERROR_NOT_YET_AVAILABLE) {
      message = "ARCore: no CPU image (ArFrame_acquireCameraImage error " +
                std::to_string(static_cast<int>(status)) + ")";
    }
    return {};
  }
  std::shared_ptr<ArImage> image(raw, ArImage_release);
  ArImageFormat format = AR_IMAGE_FORMAT_INVALID;
  std::int32_t planes = 0;
  ArImage_getFormat(s, raw, &format);
  ArImage_getNumberOfPlanes(s, raw, &planes);
  if (format != AR_IMAGE_FORMAT_YUV_420_888 || planes != 3) {
    message = "ARCore: the CPU image is format " + std::to_string(static_cast<int>(format)) +
              " with " + std::to_string(planes) + " planes, not YUV_420_888";
    return {};
  }
  YuvImage out;
  ArImage_getWidth(s, raw, &out.width);
  ArImage_getHeight(s, raw, &out.height);
  ImagePlane* targets[3] = {&out.y, &out.cb, &out.cr};
  for (std::int32_t i = 0; i < 3; ++i) {
    ImagePlane& p = *targets[i];
    std::int32_t length = 0;
    ArImage_getPlaneData(s, raw, i, &p.data, &length);
    ArImage_getPlaneRowStride(s, raw, i, &p.row_stride);
    ArImage_getPlanePixelStride(s, raw, i, &p.pixel_stride);
    p.width = i == 0 ? out.width : (out.width + 1) / 2;
    p.height = i == 0 ? out.height : (out.height + 1) / 2;
    // The last row may stop right after its last sample: never read past `length`.
    if (p.data != nullptr && p.height > 0 &&
        static_cast<std::int64_t>(p.row_stride) * (p.height - 1) +
                static_cast<std::int64_t>(p.width - 1) * p.pixel_stride + 1 >
            length) {
      message = "ARCore: CPU image plane " + std::to_string(i) + " holds " +
                std::to_string(length) + " bytes, fewer than its size and strides need";
      return {};
    }
  }
  // Android's camera YUV_420_888 is full-range BT.601 (JFIF).
  out.range = YuvRange::Full;
  out.matrix = YuvMatrix::Bt601;
  out.owner = std::move(image);
  return out;
}

}  // namespace

struct ArcoreSource::Impl {
  ArSession* session = nullptr;
  ArFrame* frame = nullptr;
  FrameAssembler assembler;
  std::int64_t last_timestamp = 0;
  int rotation = 0;
  camera::Intrinsics last_intrinsics;

  explicit Impl(ImageDelivery delivery) : assembler(delivery) {}

  [[nodiscard]] bool texture_image() const { return assembler.delivery() == ImageDelivery::None; }

  void read_rotation() {
    // Where the image's top-left corner and the end of its top edge land in the view.
    const float image_points[4] = {0.0f, 0.0f, 1.0f, 0.0f};
    float view_points[4] = {};
    ArFrame_transformCoordinates2d(
        session, frame,
        texture_image() ? AR_COORDINATES_2D_TEXTURE_NORMALIZED : AR_COORDINATES_2D_IMAGE_NORMALIZED,
        2, image_points, AR_COORDINATES_2D_VIEW_NORMALIZED, view_points);
    const int r = rotation_from_image_axis(
        {view_points[2] - view_points[0], view_points[3] - view_points[1]});
    if (r >= 0) rotation = r;
  }
};

std::unique_ptr<ArcoreSource> ArcoreSource::create(ArSession_* session, ImageDelivery image) {
  auto impl = std::make_unique<Impl>(image);
  impl->session = session;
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
  info.intrinsics = impl_->last_intrinsics;
  info.nominal_fps = 30.0;
  info.live = true;
  return info;
}

int ArcoreSource::display_rotation() const { return impl_->rotation; }

Update ArcoreSource::update(CameraFrame& out) {
  Impl& m = *impl_;
  ArSession* s = m.session;
  const ArStatus status = ArSession_update(s, m.frame);
  if (status == AR_ERROR_SESSION_PAUSED) return {FrameStatus::Waiting, {}};
  if (status == AR_ERROR_TEXTURE_NOT_SET) {
    return {FrameStatus::Failed,
            "ARCore: no camera texture was set (ArcoreSession::set_camera_texture)"};
  }
  if (status != AR_SUCCESS) {
    return {FrameStatus::Failed, "ARCore: ArSession_update failed with error " +
                                     std::to_string(static_cast<int>(status))};
  }
  std::int64_t ns = 0;
  ArFrame_getTimestamp(s, m.frame, &ns);
  // Timestamp 0: the camera has not produced an image yet.
  if (ns == 0 || ns == m.last_timestamp) return {FrameStatus::Waiting, {}};
  const bool first = m.last_timestamp == 0;
  m.last_timestamp = ns;

  std::int32_t geometry_changed = 0;
  ArFrame_getDisplayGeometryChanged(s, m.frame, &geometry_changed);
  if (geometry_changed != 0 || first) m.read_rotation();

  DeviceFrame in;
  in.timestamp = static_cast<double>(ns) * 1e-9;

  ArCamera* camera = nullptr;
  ArFrame_acquireCamera(s, m.frame, &camera);
  in.intrinsics = read_intrinsics(s, camera, m.texture_image());
  {
    // The physical camera's pose (not the display-oriented one): GL camera axes along the image's
    // rows and columns, the same image the intrinsics describe.
    const ScopedPose pose(s);
    ArCamera_getPose(s, camera, pose.get());
    in.camera_to_world = pose_matrix(s, pose.get());
  }
  ArTrackingState state = AR_TRACKING_STATE_STOPPED;
  ArTrackingFailureReason failure = AR_TRACKING_FAILURE_REASON_NONE;
  ArCamera_getTrackingState(s, camera, &state);
  ArCamera_getTrackingFailureReason(s, camera, &failure);
  ArCamera_release(camera);
  switch (state) {
    case AR_TRACKING_STATE_TRACKING:
      in.state = TrackingState::Normal;
      break;
    case AR_TRACKING_STATE_PAUSED:
      in.state = TrackingState::Limited;
      if (failure == AR_TRACKING_FAILURE_REASON_EXCESSIVE_MOTION) {
        in.reason = TrackingReason::ExcessiveMotion;
      } else if (failure == AR_TRACKING_FAILURE_REASON_INSUFFICIENT_FEATURES ||
                 failure == AR_TRACKING_FAILURE_REASON_INSUFFICIENT_LIGHT) {
        in.reason = TrackingReason::InsufficientFeatures;
      }  // NONE, BAD_STATE, CAMERA_UNAVAILABLE: initializing or relocalizing, by history
      break;
    default:
      in.state = TrackingState::NotAvailable;
      break;
  }
  // ARCore's pose is only meaningful while tracking; otherwise the last one is kept.
  in.pose_valid = state == AR_TRACKING_STATE_TRACKING;

  std::string image_message;
  if (m.texture_image()) {
    // Where ARCore shows the texture: the view's corners in OpenGL normalized device coordinates,
    // bottom-left first, into the texture's normalized coordinates.
    const float ndc[8] = {-1.0f, -1.0f, 1.0f, -1.0f, -1.0f, 1.0f, 1.0f, 1.0f};
    float uv[8] = {};
    ArFrame_transformCoordinates2d(s, m.frame,
                                   AR_COORDINATES_2D_OPENGL_NORMALIZED_DEVICE_COORDINATES, 4, ndc,
                                   AR_COORDINATES_2D_TEXTURE_NORMALIZED, uv);
    in.texture_corners.emplace();
    for (int i = 0; i < 4; ++i) (*in.texture_corners)[i] = {uv[2 * i], uv[2 * i + 1]};
  } else {
    in.image = read_image(s, m.frame, image_message);
    if (!in.image.empty() &&
        (in.image.width != in.intrinsics.width || in.image.height != in.intrinsics.height)) {
      // The intrinsics must describe the image delivered; scale them if ARCore's differ in size.
      const float sx = static_cast<float>(in.image.width) / static_cast<float>(in.intrinsics.width);
      const float sy =
          static_cast<float>(in.image.height) / static_cast<float>(in.intrinsics.height);
      in.intrinsics = {in.intrinsics.fx * sx,
                       in.intrinsics.fy * sy,
                       (in.intrinsics.cx + 0.5f) * sx - 0.5f,
                       (in.intrinsics.cy + 0.5f) * sy - 0.5f,
                       in.image.width,
                       in.image.height};
    }
  }
  m.last_intrinsics = in.intrinsics;

  ArLightEstimate* light = nullptr;
  ArLightEstimate_create(s, &light);
  ArFrame_getLightEstimate(s, m.frame, light);
  ArLightEstimateState light_state = AR_LIGHT_ESTIMATE_STATE_NOT_VALID;
  ArLightEstimate_getState(s, light, &light_state);
  if (light_state == AR_LIGHT_ESTIMATE_STATE_VALID) {
    float rgba[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    float intensity = 0.5f;
    ArLightEstimate_getColorCorrection(s, light, rgba);
    ArLightEstimate_getPixelIntensity(s, light, &intensity);
    in.light = light_from_arcore(intensity, rgba);
  }
  ArLightEstimate_destroy(light);

  ArTrackableList* list = nullptr;
  ArTrackableList_create(s, &list);
  ArSession_getAllTrackables(s, AR_TRACKABLE_PLANE, list);
  std::int32_t count = 0;
  ArTrackableList_getSize(s, list, &count);
  for (std::int32_t i = 0; i < count; ++i) {
    ArTrackable* trackable = nullptr;
    ArTrackableList_acquireItem(s, list, i, &trackable);
    ArPlane* plane = ArAsPlane(trackable);
    ArTrackingState plane_state = AR_TRACKING_STATE_STOPPED;
    ArTrackable_getTrackingState(s, trackable, &plane_state);
    ArPlane* subsumed_by = nullptr;
    ArPlane_acquireSubsumedBy(s, plane, &subsumed_by);
    // A subsumed plane has been merged into another, which is listed itself.
    if (plane_state == AR_TRACKING_STATE_TRACKING && subsumed_by == nullptr) {
      DevicePlane p;
      p.key = key_of(trackable);
      const ScopedPose centre(s);
      ArPlane_getCenterPose(s, plane, centre.get());
      p.center_to_world = pose_matrix(s, centre.get());
      ArPlane_getExtentX(s, plane, &p.extent.x);
      ArPlane_getExtentZ(s, plane, &p.extent.y);
      in.planes.push_back(p);
    }
    if (subsumed_by != nullptr) ArTrackable_release(ArAsTrackable(subsumed_by));
    ArTrackable_release(trackable);
  }
  ArTrackableList_destroy(list);

  Update u = m.assembler.assemble(in, out);
  if (u.status == FrameStatus::NewFrame && !image_message.empty()) {
    u = {FrameStatus::Failed, image_message};
  }
  return u;
}

std::optional<HitResult> ArcoreSource::hit_test(glm::vec2 view_pixel) const {
  const Impl& m = *impl_;
  if (m.last_timestamp == 0) return std::nullopt;
  const ArSession* s = m.session;
  ArHitResultList* list = nullptr;
  ArHitResultList_create(s, &list);
  ArFrame_hitTest(s, m.frame, view_pixel.x, view_pixel.y, list);
  std::int32_t count = 0;
  ArHitResultList_getSize(s, list, &count);
  std::optional<HitResult> best;
  ArHitResult* hit = nullptr;
  ArHitResult_create(s, &hit);
  // The list is sorted nearest first; take the first hit inside a tracked plane's polygon.
  for (std::int32_t i = 0; i < count && !best; ++i) {
    ArHitResultList_getItem(s, list, i, hit);
    ArTrackable* trackable = nullptr;
    ArHitResult_acquireTrackable(s, hit, &trackable);
    if (trackable == nullptr) continue;
    ArTrackableType type = AR_TRACKABLE_NOT_VALID;
    ArTrackingState state = AR_TRACKING_STATE_STOPPED;
    ArTrackable_getType(s, trackable, &type);
    ArTrackable_getTrackingState(s, trackable, &state);
    if (type == AR_TRACKABLE_PLANE && state == AR_TRACKING_STATE_TRACKING) {
      const ScopedPose pose(s);
      ArHitResult_getHitPose(s, hit, pose.get());
      std::int32_t inside = 0;
      ArPlane_isPoseInPolygon(s, ArAsPlane(trackable), pose.get(), &inside);
      if (inside != 0) {
        HitResult r;
        r.plane_id = m.assembler.plane_id(key_of(trackable));
        r.hit_to_world = pose_matrix(s, pose.get());
        r.position = glm::vec3(r.hit_to_world[3]);
        ArHitResult_getDistance(s, hit, &r.distance);
        best = r;
      }
    }
    ArTrackable_release(trackable);
  }
  ArHitResult_destroy(hit);
  ArHitResultList_destroy(list);
  return best;
}

}  // namespace posable::ar
