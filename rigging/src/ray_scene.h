#pragma once
// Ray queries against a triangle mesh through Embree: first-hit distance and occlusion.

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace posable::rigging {

class RayScene {
 public:
  /// Builds a BVH over the mesh (normalized coordinates); the scene copies what it needs, so the
  /// matrices may go after construction. Any thread. If Embree fails (no device, out of memory)
  /// ok() is false, error() says why, and every query finds nothing.
  ///
  /// Embree builds the BVH on `build_threads` threads, the calling one among them (0: every
  /// hardware thread); the queries' answers do not depend on it. The live scenes of one build
  /// thread count share one Embree device (creating a device starts Embree's worker threads);
  /// the device goes with the last scene that holds it.
  RayScene(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& triangles,
           int build_threads = 0);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  [[nodiscard]] bool ok() const;
  [[nodiscard]] const std::string& error() const;

  /// A ray or segment: origin + t * direction for t in (t_near, t_far).
  struct Segment {
    Eigen::Vector3d origin;
    Eigen::Vector3d direction;  // unit length
    double t_near;
    double t_far;
  };

  // Queries are const and safe from any number of threads at once.

  /// Distance along the unit direction to the first surface in (t_near, t_far), or +inf.
  [[nodiscard]] double first_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                 double t_near, double t_far) const;

  /// Whether any surface lies strictly between origin + t_near * dir and origin + t_far * dir.
  [[nodiscard]] bool occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                              double t_near, double t_far) const;

  // Inside and outside, for closed shells that may overlap (a self-intersecting model, such as
  // an arm pushed into the body as modelled figures often are, is the union of its shells).
  // Walks longer than `max_crossings` surfaces give up.

  /// How many shells hold `p`: the surfaces a fixed ray from p leaves through, less those it
  /// enters through. -1 when the ray crosses too many.
  [[nodiscard]] int shells_around(const Eigen::Vector3d& p, int max_crossings = 32) const;

  /// Whether the way from `from`, which `shells` shells hold, to within `margin` of `to` stays
  /// inside at least one of them: a surface crossed into another shell is no obstacle.
  [[nodiscard]] bool inside_way(const Eigen::Vector3d& from, int shells, const Eigen::Vector3d& to,
                                double margin, int max_crossings = 32) const;

  /// The surfaces crossed from `from` to `to`, in order, as (parameter in (0, 1), +1 going in or
  /// -1 coming out). False when there are more than `max_crossings`.
  bool crossings(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                 std::vector<std::pair<double, int>>& out, int max_crossings = 32) const;

  /// occluded() of every segment: blocked[k] for segments[k]. Sizes must match.
  void occluded(std::span<const Segment> segments, std::span<char> blocked) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace posable::rigging
