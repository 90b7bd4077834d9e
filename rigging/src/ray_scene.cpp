#include "ray_scene.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <embree3/rtcore.h>
#include <Eigen/Geometry>

namespace posable::rigging {
namespace {

// An Embree device that builds on `threads` threads (0: every hardware thread) and the first
// error Embree reported on it. Scenes hold it by shared_ptr, so it lives exactly as long as some
// scene uses it.
class Device {
 public:
  explicit Device(int threads)
      : handle_(rtcNewDevice(("verbose=0,threads=" + std::to_string(threads)).c_str())) {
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

// The device every live scene of one build thread count shares; a new one once the last such
// scene has gone.
std::shared_ptr<Device> shared_device(int threads) {
  static std::mutex mutex;
  static std::map<int, std::weak_ptr<Device>> current;
  const std::lock_guard lock(mutex);
  std::shared_ptr<Device> device = current[threads].lock();
  if (!device) {
    device = std::make_shared<Device>(threads);
    current[threads] = device;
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

// How far (relative) past a query's ends Embree is asked to look, so that the faces the exact
// distance puts just inside are among those it offers.
constexpr double widen = 1e-5;

// The scene's triangles as Embree holds them (its own copies, alive as long as the scene).
struct Faces {
  const float* vertices = nullptr;
  const unsigned* indices = nullptr;

  // Where the ray meets the plane of triangle `prim`, and whether it leaves through the front,
  // in double precision from the scene's vertices: the same on every architecture, where
  // Embree's kernels (with and without fused multiply-adds, 4 or 8 wide) round what they report
  // each their own way. `t` stays `fallback` when the ray runs along the plane.
  struct Meeting {
    double t;
    bool outwards;
  };
  [[nodiscard]] Meeting meet(unsigned prim, const Eigen::Vector3d& origin,
                             const Eigen::Vector3d& direction, double fallback) const {
    const auto corner = [&](int k) {
      const float* v = vertices + 3 * static_cast<std::size_t>(indices[3 * prim + k]);
      return Eigen::Vector3d(v[0], v[1], v[2]);
    };
    const Eigen::Vector3d a = corner(0);
    // (v1 - v0) x (v2 - v0), as Embree's geometric normal: outward for counter-clockwise faces.
    const Eigen::Vector3d n = (corner(1) - a).cross(corner(2) - a);
    const double along = n.dot(direction);
    return {along != 0.0 ? n.dot(a - origin) / along : fallback, along > 0.0};
  }
};

// What every query passes Embree, so that the faces Embree finds are judged by their exact
// distance. Near a query's ends (a face around the vertex a ray leaves, a surface just short of
// the bone it aims at) Embree's rounding would otherwise decide, and differently on each
// architecture. Embree is asked to look a little past both ends (`widen`) and offers each face
// it finds to on_face():
// - a query of segments (each ray's id is its segment's index) keeps only the faces inside the
//   segment's bounds;
// - a walk notes every face with its exact distance and turns it down, so that the traversal
//   goes on to the end; it then takes them in the order of that distance (and face index),
//   whatever order Embree's kernels met them in, and decides itself which of two faces at one
//   place (the two sides of a sheet, the faces on either side of an edge) counts.
struct Query {
  RTCIntersectContext base{};  // first, so that Embree's pointer to it is one to the whole
  const Faces* faces = nullptr;
  const RayScene::Segment* segments = nullptr;  // a query of segments, or
  struct Meet {
    double t;
    unsigned prim;
    bool outwards;
  };
  std::vector<Meet>* meets = nullptr;  // a walk: every face it meets, up to `cap`
  const RayScene::Segment* walked = nullptr;
  std::size_t cap = 0;

  explicit Query(const Faces& f) : faces(&f) { rtcInitIntersectContext(&base); }

  static void on_face(const RTCFilterFunctionNArguments* args) {
    const auto* self = reinterpret_cast<const Query*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
      if (args->valid[i] != -1) continue;
      const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
      const RayScene::Segment& s = self->meets != nullptr
                                       ? *self->walked
                                       : self->segments[RTCRayN_id(args->ray, args->N, i)];
      const double rounded = RTCRayN_tfar(args->ray, args->N, i);
      // Far from both ends (by much more than a float's rounding in coordinates of about 1),
      // Embree's distance decides as the exact one would.
      const double guard = 1e-5 * (1.0 + rounded);
      if (self->meets == nullptr && rounded > s.t_near + guard && rounded < s.t_far - guard) {
        continue;
      }
      const Faces::Meeting m = self->faces->meet(prim, s.origin, s.direction, rounded);
      if (self->meets == nullptr) {
        if (!(m.t > s.t_near && m.t < s.t_far)) args->valid[i] = 0;
      } else if (self->meets->size() <= self->cap) {  // past the cap, let stand: Embree stops soon
        self->meets->push_back({m.t, prim, m.outwards});
        args->valid[i] = 0;
      }
    }
  }
};

}  // namespace

struct RayScene::Impl {
  explicit Impl(int threads) : device(shared_device(std::max(threads, 0))) {}

  std::shared_ptr<Device> device;
  RTCScene scene = nullptr;
  std::string error;
  Faces faces;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }
};

RayScene::RayScene(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& triangles,
                   int build_threads)
    : impl_(std::make_unique<Impl>(build_threads)) {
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
  s.faces = {vertices, indices};
  if (s.scene == nullptr || geometry == nullptr || vertices == nullptr || indices == nullptr) {
    if (geometry != nullptr) rtcReleaseGeometry(geometry);
    s.error = s.device->take_error();
    if (s.error.empty()) s.error = "ray queries failed: Embree could not make the scene";
    return;
  }
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetGeometryIntersectFilterFunction(geometry, &Query::on_face);
  rtcSetGeometryOccludedFilterFunction(geometry, &Query::on_face);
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
  const Segment segment{origin, direction, t_near, t_far};
  Query query(impl_->faces);
  query.segments = &segment;
  RTCRayHit hit{};
  hit.ray = make_ray(origin, direction, t_near * (1.0 - widen), t_far * (1.0 + widen));
  hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &query.base, &hit);
  if (hit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return inf;
  return impl_->faces.meet(hit.hit.primID, origin, direction, hit.ray.tfar).t;
}

bool RayScene::occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                        double t_near, double t_far) const {
  const Segment segment{origin, direction, t_near, t_far};
  char blocked = 0;
  occluded(std::span(&segment, 1), std::span(&blocked, 1));
  return blocked != 0;
}

namespace {

// Walks the ray from `origin` along unit `direction` up to `t_far`, calling cross(t, outwards)
// at each surface it crosses until that returns false. False when it stopped so or crossed more
// than `max_crossings`; true when it got through. Faces within a relative hair of each other
// are one place: going in there counts before coming out, and each way once.
template <typename Cross>
bool walk(RTCScene scene, const Faces& faces, const Eigen::Vector3d& origin,
          const Eigen::Vector3d& direction, double t_far, int max_crossings, const Cross& cross) {
  const RayScene::Segment segment{origin, direction, 0.0, t_far};
  std::vector<Query::Meet> meets;
  Query query(faces);
  query.meets = &meets;
  query.walked = &segment;
  query.cap = 4 * static_cast<std::size_t>(max_crossings) + 4;
  RTCRayHit hit{};
  hit.ray = make_ray(origin, direction, 0.0, t_far * (1.0 + widen));
  hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &query.base, &hit);
  if (meets.size() > query.cap) return false;
  std::erase_if(meets, [&](const Query::Meet& m) { return !(m.t < t_far); });
  std::sort(meets.begin(), meets.end(), [](const Query::Meet& x, const Query::Meet& y) {
    return x.t < y.t || (x.t == y.t && x.prim < y.prim);
  });
  int crossed = 0;
  for (std::size_t first = 0; first < meets.size();) {
    const double t = std::max(meets[first].t, 0.0);
    bool in = false;
    bool out = false;
    std::size_t next = first;
    for (; next < meets.size() && meets[next].t <= meets[first].t + 1e-6 * t; ++next) {
      (meets[next].outwards ? out : in) = true;
    }
    first = next;
    for (const bool outwards : {false, true}) {
      if (!(outwards ? out : in)) continue;
      if (++crossed > max_crossings) return false;
      if (!cross(t, outwards)) return false;
    }
  }
  return true;
}

}  // namespace

int RayScene::shells_around(const Eigen::Vector3d& p, int max_crossings) const {
  if (impl_->scene == nullptr) return -1;
  // Off the axes and diagonals, where the faces of modelled shapes line up.
  const Eigen::Vector3d direction = Eigen::Vector3d(0.5377, 0.6121, 0.5797).normalized();
  int shells = 0;
  const bool through =
      walk(impl_->scene, impl_->faces, p, direction, std::numeric_limits<double>::infinity(),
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
  return walk(impl_->scene, impl_->faces, from, way / length, length - margin, max_crossings,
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
  return walk(impl_->scene, impl_->faces, from, way / length, length, max_crossings,
              [&](double t, bool outwards) {
                out.emplace_back(t / length, outwards ? -1 : 1);
                return true;
              });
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
  Query query(impl_->faces);
  for (std::size_t first = 0; first < segments.size(); first += batch) {
    const std::size_t count = std::min(batch, segments.size() - first);
    query.segments = segments.data() + first;
    for (std::size_t k = 0; k < count; ++k) {
      const Segment& s = segments[first + k];
      rays[k] = make_ray(s.origin, s.direction, s.t_near * (1.0 - widen), s.t_far * (1.0 + widen));
      rays[k].id = static_cast<unsigned>(k);
    }
    rtcOccluded1M(impl_->scene, &query.base, rays, static_cast<unsigned>(count), sizeof(RTCRay));
    for (std::size_t k = 0; k < count; ++k) blocked[first + k] = was_occluded(rays[k]);
  }
}

}  // namespace posable::rigging
