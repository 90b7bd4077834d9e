#pragma once
// A uniform hash grid over points for fixed-radius and nearest-point queries.

#include <cstdint>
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
          const int cell = find(pack({x, y, z}));
          if (cell < 0) continue;
          for (int k = start_[cell]; k < start_[cell + 1]; ++k) {
            const int i = order_[k];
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
  /// The cell with packed key `key`, or -1 when no point lies in it.
  [[nodiscard]] int find(std::uint64_t key) const {
    for (std::size_t slot = slot_of(key);; slot = (slot + 1) & mask_) {
      const int cell = table_[slot];
      if (cell < 0 || keys_[static_cast<std::size_t>(cell)] == key) return cell;
    }
  }
  [[nodiscard]] std::size_t slot_of(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
  }

  const Eigen::MatrixX3d& points_;
  double cell_;
  // The points sorted by cell (in index order within one), each cell's run of them, and an
  // open-addressing table from packed key to cell: flat arrays, so building the grid allocates
  // four times and a lookup touches a line or two, where a map of vectors allocates per cell.
  std::vector<int> order_;           // point indices, grouped by cell
  std::vector<int> start_;           // cell c holds order_[start_[c], start_[c + 1])
  std::vector<std::uint64_t> keys_;  // packed key of each cell
  std::vector<int> table_;           // -1: empty slot
  std::size_t mask_ = 0;
  int shift_ = 0;
  Key min_{}, max_{};
};

}  // namespace posable::rigging
