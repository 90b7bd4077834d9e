#include "point_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace posable::rigging {

PointGrid::PointGrid(const Eigen::MatrixX3d& points, double cell) : points_(points), cell_(cell) {
  min_ = {std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max(),
          std::numeric_limits<std::int64_t>::max()};
  max_ = {std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::min(),
          std::numeric_limits<std::int64_t>::min()};
  const auto n = static_cast<std::size_t>(points.rows());
  std::vector<std::pair<std::uint64_t, int>> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Key k = key_of(points.row(static_cast<Eigen::Index>(i)).transpose());
    keyed[i] = {pack(k), static_cast<int>(i)};
    min_ = {std::min(min_.x, k.x), std::min(min_.y, k.y), std::min(min_.z, k.z)};
    max_ = {std::max(max_.x, k.x), std::max(max_.y, k.y), std::max(max_.z, k.z)};
  }
  std::sort(keyed.begin(), keyed.end());
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    order_[i] = keyed[i].second;
    if (i == 0 || keyed[i].first != keyed[i - 1].first) {
      keys_.push_back(keyed[i].first);
      start_.push_back(static_cast<int>(i));
    }
  }
  start_.push_back(static_cast<int>(n));
  // A table at most a quarter full, of a power-of-two size.
  std::size_t size = 2;
  int bits = 1;
  while (size < 4 * keys_.size()) {
    size *= 2;
    ++bits;
  }
  mask_ = size - 1;
  shift_ = 64 - bits;
  table_.assign(size, -1);
  for (std::size_t c = 0; c < keys_.size(); ++c) {
    std::size_t slot = slot_of(keys_[c]);
    while (table_[slot] >= 0) slot = (slot + 1) & mask_;
    table_[slot] = static_cast<int>(c);
  }
}

PointGrid::Key PointGrid::key_of(const Eigen::Vector3d& p) const {
  // Clamped so that far points (unused vertices of a hostile file) convert without overflow.
  const auto cell = [this](double x) {
    return static_cast<std::int64_t>(std::clamp(std::floor(x / cell_), -1e12, 1e12));
  };
  return {cell(p.x()), cell(p.y()), cell(p.z())};
}

std::uint64_t PointGrid::pack(const Key& k) {
  // 21 bits per axis: normalized meshes span a few thousand cells at most.
  const auto m = [](std::int64_t v) { return static_cast<std::uint64_t>(v) & 0x1FFFFFu; };
  return m(k.x) | (m(k.y) << 21) | (m(k.z) << 42);
}

int PointGrid::nearest(const Eigen::Vector3d& p) const {
  if (points_.rows() == 0) return -1;
  const Key k = key_of(p);
  // Rings out to the farthest cell that holds points: p may lie outside their box.
  const auto reach_axis = [](std::int64_t c, std::int64_t lo, std::int64_t hi) {
    return std::max(std::abs(c - lo), std::abs(hi - c));
  };
  const std::int64_t span =
      std::max({reach_axis(k.x, min_.x, max_.x), reach_axis(k.y, min_.y, max_.y),
                reach_axis(k.z, min_.z, max_.z)});
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::int64_t ring = 0; ring <= span; ++ring) {
    if (ring > 8) {  // far from everything: a linear scan is cheaper than more rings
      for (int i = 0; i < points_.rows(); ++i) {
        const double d2 = (points_.row(i).transpose() - p).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best = i;
        }
      }
      break;
    }
    for (std::int64_t dx = -ring; dx <= ring; ++dx)
      for (std::int64_t dy = -ring; dy <= ring; ++dy)
        for (std::int64_t dz = -ring; dz <= ring; ++dz) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != ring) continue;
          const int cell = find(pack({k.x + dx, k.y + dy, k.z + dz}));
          if (cell < 0) continue;
          for (int c = start_[cell]; c < start_[cell + 1]; ++c) {
            const int i = order_[c];
            const double d2 = (points_.row(i).transpose() - p).squaredNorm();
            if (d2 < best_d2 || (d2 == best_d2 && i < best)) {
              best_d2 = d2;
              best = i;
            }
          }
        }
    // Everything in later rings is at least ring * cell away.
    const double reach = static_cast<double>(ring) * cell_;
    if (best >= 0 && best_d2 <= reach * reach) break;
  }
  return best;
}

}  // namespace posable::rigging
