#pragma once
// A uniform hash grid over points for fixed-radius and nearest-point queries.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace posable::rigging {

class PointGrid {
 public:
  /// Indexes rows of `points` (kept by reference) with cubic cells of side `cell`.
  PointGrid(const Eigen::MatrixX3d& points, double cell);

  /// Calls f(index, squared distance) for every point within `radius` of p (radius <= cell), in
  /// no particular order. Only the cells the ball overlaps are visited (at most 2 per axis).
  template <class F>
  void for_each_near(const Eigen::Vector3d& p, double radius, F&& f) const {
    const double reach = radius * (1.0 + 1e-9);  // rounding may not move a point out of range
    const Key lo = key_of(p - Eigen::Vector3d::Constant(reach));
    const Key hi = key_of(p + Eigen::Vector3d::Constant(reach));
    const double r2 = radius * radius;
    for (std::int64_t x = lo.x; x <= hi.x; ++x)
      for (std::int64_t y = lo.y; y <= hi.y; ++y)
        for (std::int64_t z = lo.z; z <= hi.z; ++z) {
          auto it = cells_.find(pack({x, y, z}));
          if (it == cells_.end()) continue;
          for (int i : it->second) {
            const double d2 = (points_.row(i).transpose() - p).squaredNorm();
            if (d2 <= r2) f(i, d2);
          }
        }
  }

  /// Index of the point nearest to p (searching outwards ring by ring); -1 if empty.
  [[nodiscard]] int nearest(const Eigen::Vector3d& p) const;

 private:
  struct Key {
    std::int64_t x, y, z;
  };
  [[nodiscard]] Key key_of(const Eigen::Vector3d& p) const;
  static std::uint64_t pack(const Key& k);

  const Eigen::MatrixX3d& points_;
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
  Key min_{}, max_{};
};

}  // namespace posable::rigging
