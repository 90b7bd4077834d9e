#pragma once
// Ray queries against a triangle mesh through Embree: first-hit distance and occlusion.

#include <Eigen/Core>

namespace posable::rigging {

class RayScene {
 public:
  /// Builds a BVH over the mesh (normalized coordinates). Any thread; queries are thread-safe.
  RayScene(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& triangles);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  /// Distance along the unit direction to the first surface in (t_near, t_far), or +inf.
  [[nodiscard]] double first_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                 double t_near, double t_far) const;

  /// Whether any surface lies strictly between origin + t_near * dir and origin + t_far * dir.
  [[nodiscard]] bool occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                              double t_near, double t_far) const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace posable::rigging
