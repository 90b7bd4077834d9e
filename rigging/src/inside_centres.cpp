#include "inside_centres.h"

#include <limits>

namespace posable::rigging {

int move_centres_inside(SphereMesh& spheres, const CollapseHistory& history,
                        const std::vector<int>& part_of, const RayScene& rays) {
  const std::size_t count = spheres.spheres.size();
  const std::size_t n = spheres.sphere_of.size();
  if (history.medial.size() != n || part_of.size() != n) return 0;
  // Patches with open surface in them, or over several parts (whose vertices see the sphere
  // where it is, from their own part), stay; so do centres inside.
  std::vector<char> stays(count, 0);
  std::vector<int> part(count, -1);
  for (std::size_t v = 0; v < n; ++v) {
    const auto s = static_cast<std::size_t>(spheres.sphere_of[v]);
    if (!history.medial[v].allFinite() || (part[s] >= 0 && part[s] != part_of[v])) stays[s] = 1;
    part[s] = part_of[v];
  }
  int outside = 0;
  for (std::size_t s = 0; s < count; ++s) {
    if (stays[s]) continue;
    stays[s] = rays.shells_around(spheres.spheres[s].center) == 0 ? 0 : 1;
    outside += stays[s] ? 0 : 1;
  }
  if (outside == 0) return 0;
  // The patch's medial point nearest to the centre (the first of equals, in vertex order).
  std::vector<double> best(count, std::numeric_limits<double>::infinity());
  std::vector<int> nearest(count, -1);
  for (std::size_t v = 0; v < n; ++v) {
    const auto s = static_cast<std::size_t>(spheres.sphere_of[v]);
    if (stays[s]) continue;
    const double d = (history.medial[v] - spheres.spheres[s].center).squaredNorm();
    if (d < best[s]) {
      best[s] = d;
      nearest[s] = static_cast<int>(v);
    }
  }
  int moved = 0;
  for (std::size_t s = 0; s < count; ++s) {
    if (nearest[s] < 0) continue;
    const Eigen::Vector3d& inside = history.medial[static_cast<std::size_t>(nearest[s])];
    // A chord can end on a surface that is not the shape's far side, so its middle may be
    // outside as well.
    if (rays.shells_around(inside) <= 0) continue;
    spheres.spheres[s].center = inside;
    ++moved;
  }
  return moved;
}

}  // namespace posable::rigging
