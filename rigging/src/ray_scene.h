#pragma once
// Ray queries against a triangle mesh through Embree: first-hit distance and occlusion.

#include <vector>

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

  struct Segment {
    Eigen::Vector3d origin;
    Eigen::Vector3d direction;  // unit length
    double t_near;
    double t_far;
  };

  /// occluded() for many segments in one call, which lets Embree trace them as a stream;
  /// blocked[k] is set for segment k.
  void occluded(const std::vector<Segment>& segments, std::vector<char>& blocked) const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace posable::rigging
