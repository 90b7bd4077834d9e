#include "bone_spacing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace posable::rigging {

std::vector<double> bone_spacing(const std::vector<Sphere>& bones) {
  const auto b = static_cast<int>(bones.size());
  std::vector<double> spacing(bones.size(), std::numeric_limits<double>::infinity());
  std::vector<int> order(bones.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    const double a = bones[x].center.x(), c = bones[y].center.x();
    return a < c || (a == c && x < y);
  });
  for (int k = 0; k < b; ++k) {
    const Eigen::Vector3d& p = bones[order[k]].center;
    double best2 = std::numeric_limits<double>::infinity();
    // Outwards along x on both sides until the gap in x alone exceeds the best distance.
    for (int step : {-1, 1}) {
      for (int m = k + step; m >= 0 && m < b; m += step) {
        const Eigen::Vector3d& q = bones[order[m]].center;
        const double dx = q.x() - p.x();
        if (dx * dx > best2) break;
        best2 = std::min(best2, (q - p).squaredNorm());
      }
    }
    spacing[order[k]] = std::sqrt(best2);
  }
  return spacing;
}

}  // namespace posable::rigging
