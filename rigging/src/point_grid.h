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

  /// Calls f(index, squared distance) for every point within `radius` of p (radius <= cell).
  template <class F>
  void for_each_near(const Eigen::Vector3d& p, double radius, F&& f) const {
    const Key k = key_of(p);
    const double r2 = radius * radius;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(pack({k.x + dx, k.y + dy, k.z + dz}));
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
