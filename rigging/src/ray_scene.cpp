#include "ray_scene.h"

#include <cmath>
#include <limits>

#include <embree3/rtcore.h>

namespace posable::rigging {
namespace {

// One device for the process: creating one spawns Embree's thread pool.
RTCDevice shared_device() {
  static RTCDevice device = rtcNewDevice("verbose=0");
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

}  // namespace

struct RayScene::Impl {
  RTCScene scene = nullptr;
};

RayScene::RayScene(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& triangles)
    : impl_(new Impl) {
  RTCDevice device = shared_device();
  impl_->scene = rtcNewScene(device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
      static_cast<std::size_t>(positions.rows())));
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = static_cast<float>(positions(i, k));
  }
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
      static_cast<std::size_t>(triangles.rows())));
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) indices[3 * t + k] = static_cast<unsigned>(triangles(t, k));
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
}

RayScene::~RayScene() {
  rtcReleaseScene(impl_->scene);
  delete impl_;
}

double RayScene::first_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                           double t_near, double t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit hit{};
  hit.ray = make_ray(origin, direction, t_near, t_far);
  hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &hit);
  return hit.hit.geomID == RTC_INVALID_GEOMETRY_ID ? std::numeric_limits<double>::infinity()
                                                   : static_cast<double>(hit.ray.tfar);
}

bool RayScene::occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                        double t_near, double t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray = make_ray(origin, direction, t_near, t_far);
  rtcOccluded1(impl_->scene, &context, &ray);
  return std::isinf(ray.tfar) && ray.tfar < 0.0f;
}

void RayScene::occluded(const std::vector<Segment>& segments, std::vector<char>& blocked) const {
  std::vector<RTCRay> rays(segments.size());
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Segment& s = segments[k];
    rays[k] = make_ray(s.origin, s.direction, s.t_near, s.t_far);
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  if (!rays.empty()) {
    rtcOccluded1M(impl_->scene, &context, rays.data(), static_cast<unsigned>(rays.size()),
                  sizeof(RTCRay));
  }
  blocked.resize(segments.size());
  for (std::size_t k = 0; k < rays.size(); ++k) {
    blocked[k] = std::isinf(rays[k].tfar) && rays[k].tfar < 0.0f;
  }
}

}  // namespace posable::rigging
