#include "ray_scene.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <utility>

#include <embree3/rtcore.h>

namespace posable::rigging {
namespace {

// An Embree device and the first error Embree reported on it. Scenes hold it by shared_ptr, so
// it lives exactly as long as some scene uses it.
class Device {
 public:
  Device() : handle_(rtcNewDevice("verbose=0")) {
    if (handle_ == nullptr) {
      record(rtcGetDeviceError(nullptr), "Embree could not create a device");
      return;
    }
    rtcSetDeviceErrorFunction(handle_, &Device::on_error, this);
  }
  ~Device() {
    if (handle_ != nullptr) rtcReleaseDevice(handle_);
  }
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  [[nodiscard]] RTCDevice handle() const { return handle_; }

  /// The first error since the last call (and any still pending in Embree), then clears it.
  std::string take_error() {
    if (handle_ != nullptr) {
      const RTCError pending = rtcGetDeviceError(handle_);
      if (pending != RTC_ERROR_NONE) record(pending, nullptr);
    }
    const std::lock_guard lock(mutex_);
    return std::exchange(error_, {});
  }

 private:
  static void on_error(void* self, RTCError code, const char* message) {
    static_cast<Device*>(self)->record(code, message);
  }

  void record(RTCError code, const char* message) {
    const std::lock_guard lock(mutex_);
    if (!error_.empty()) return;
    error_ = "ray queries failed (Embree error " + std::to_string(static_cast<int>(code));
    error_ += message != nullptr ? std::string(": ") + message + ")" : std::string(")");
  }

  RTCDevice handle_;
  std::mutex mutex_;
  std::string error_;
};

// The device every live scene shares; a new one once the last scene has gone.
std::shared_ptr<Device> shared_device() {
  static std::mutex mutex;
  static std::weak_ptr<Device> current;
  const std::lock_guard lock(mutex);
  std::shared_ptr<Device> device = current.lock();
  if (!device) {
    device = std::make_shared<Device>();
    current = device;
  }
  return device;
}

RTCRay make_ray(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_near, double t_far) {
  RTCRay ray{};
  ray.org_x = static_cast<float>(o.x());
  ray.org_y = static_cast<float>(o.y());
  ray.org_z = static_cast<float>(o.z());
  ray.dir_x = static_cast<float>(d.x());
  ray.dir_y = static_cast<float>(d.y());
  ray.dir_z = static_cast<float>(d.z());
  ray.tnear = static_cast<float>(t_near);
  ray.tfar = static_cast<float>(t_far);
  ray.mask = 0xFFFFFFFFu;
  ray.flags = 0;
  ray.time = 0.0f;
  return ray;
}

// Embree marks an occluded ray by setting tfar to -inf.
bool was_occluded(const RTCRay& ray) { return std::isinf(ray.tfar) && ray.tfar < 0.0f; }

}  // namespace

struct RayScene::Impl {
  std::shared_ptr<Device> device = shared_device();
  RTCScene scene = nullptr;
  std::string error;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }
};

RayScene::RayScene(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& triangles)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  const RTCDevice device = s.device->handle();
  if (device == nullptr) {
    s.error = s.device->take_error();
    return;
  }
  s.scene = rtcNewScene(device);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                              3 * sizeof(float), static_cast<std::size_t>(positions.rows())));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), static_cast<std::size_t>(triangles.rows())));
  if (s.scene == nullptr || geometry == nullptr || vertices == nullptr || indices == nullptr) {
    if (geometry != nullptr) rtcReleaseGeometry(geometry);
    s.error = s.device->take_error();
    if (s.error.empty()) s.error = "ray queries failed: Embree could not make the scene";
    return;
  }
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = static_cast<float>(positions(i, k));
  }
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) indices[3 * t + k] = static_cast<unsigned>(triangles(t, k));
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(s.scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(s.scene);
  s.error = s.device->take_error();
  if (!s.error.empty()) {
    rtcReleaseScene(s.scene);
    s.scene = nullptr;
  }
}

RayScene::~RayScene() = default;

bool RayScene::ok() const { return impl_->scene != nullptr; }
const std::string& RayScene::error() const { return impl_->error; }

double RayScene::first_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                           double t_near, double t_far) const {
  const double inf = std::numeric_limits<double>::infinity();
  if (impl_->scene == nullptr) return inf;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit hit{};
  hit.ray = make_ray(origin, direction, t_near, t_far);
  hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &hit);
  return hit.hit.geomID == RTC_INVALID_GEOMETRY_ID ? inf : static_cast<double>(hit.ray.tfar);
}

bool RayScene::occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                        double t_near, double t_far) const {
  if (impl_->scene == nullptr) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray = make_ray(origin, direction, t_near, t_far);
  rtcOccluded1(impl_->scene, &context, &ray);
  return was_occluded(ray);
}

namespace {

// Walks the ray from `origin` along unit `direction` up to `t_far`, calling cross(t, outwards)
// at each surface it crosses until that returns false. False when it stopped so or crossed more
// than `max_crossings`; true when it got through.
template <typename Cross>
bool walk(RTCScene scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
          double t_far, int max_crossings, const Cross& cross) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  float from = 0.0f;
  for (int k = 0; k <= max_crossings; ++k) {
    RTCRayHit hit{};
    hit.ray = make_ray(origin, direction, from, t_far);
    hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &hit);
    if (hit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return true;
    if (k == max_crossings) return false;
    // Embree's geometric normal is (v1 - v0) x (v2 - v0): outward for counter-clockwise faces.
    const double facing =
        hit.hit.Ng_x * direction.x() + hit.hit.Ng_y * direction.y() + hit.hit.Ng_z * direction.z();
    if (!cross(static_cast<double>(hit.ray.tfar), facing > 0.0)) return false;
    // On past the hit by a relative hair, so that the face across an edge the ray passes
    // through does not count the same crossing twice.
    from = std::nextafter(hit.ray.tfar, std::numeric_limits<float>::infinity()) * (1.0f + 1e-6f);
  }
  return false;
}

}  // namespace

int RayScene::shells_around(const Eigen::Vector3d& p, int max_crossings) const {
  if (impl_->scene == nullptr) return -1;
  // Off the axes and diagonals, where the faces of modelled shapes line up.
  const Eigen::Vector3d direction = Eigen::Vector3d(0.5377, 0.6121, 0.5797).normalized();
  int shells = 0;
  const bool through = walk(impl_->scene, p, direction, std::numeric_limits<double>::infinity(),
                            max_crossings, [&](double, bool outwards) {
                              shells += outwards ? 1 : -1;
                              return true;
                            });
  return through ? shells : -1;
}

bool RayScene::inside_way(const Eigen::Vector3d& from, int shells, const Eigen::Vector3d& to,
                          double margin, int max_crossings) const {
  if (impl_->scene == nullptr || shells < 1) return false;
  const Eigen::Vector3d way = to - from;
  const double length = way.norm();
  if (!(length > margin)) return length <= margin;
  return walk(impl_->scene, from, way / length, length - margin, max_crossings,
              [&](double, bool outwards) {
                shells += outwards ? -1 : 1;
                return shells > 0;
              });
}

bool RayScene::crossings(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                         std::vector<std::pair<double, int>>& out, int max_crossings) const {
  out.clear();
  if (impl_->scene == nullptr) return false;
  const Eigen::Vector3d way = to - from;
  const double length = way.norm();
  if (!(length > 0.0)) return true;
  return walk(impl_->scene, from, way / length, length, max_crossings,
              [&](double t, bool outwards) {
                out.emplace_back(t / length, outwards ? -1 : 1);
                return true;
              });
}

void RayScene::first_hits(std::span<const Segment> segments, std::span<double> distance) const {
  assert(segments.size() == distance.size());
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Segment& s = segments[k];
    distance[k] = first_hit(s.origin, s.direction, s.t_near, s.t_far);
  }
}

void RayScene::occluded(std::span<const Segment> segments, std::span<char> blocked) const {
  assert(segments.size() == blocked.size());
  if (impl_->scene == nullptr) {
    std::fill(blocked.begin(), blocked.end(), char{0});
    return;
  }
  // Embree traces a batch of rays as a stream.
  constexpr std::size_t batch = 256;
  RTCRay rays[batch];
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (std::size_t first = 0; first < segments.size(); first += batch) {
    const std::size_t count = std::min(batch, segments.size() - first);
    for (std::size_t k = 0; k < count; ++k) {
      const Segment& s = segments[first + k];
      rays[k] = make_ray(s.origin, s.direction, s.t_near, s.t_far);
    }
    rtcOccluded1M(impl_->scene, &context, rays, static_cast<unsigned>(count), sizeof(RTCRay));
    for (std::size_t k = 0; k < count; ++k) blocked[first + k] = was_occluded(rays[k]);
  }
}

}  // namespace posable::rigging
