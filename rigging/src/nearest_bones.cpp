#include "nearest_bones.h"

#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace posable::rigging {

int reach_along_surface(const Eigen::MatrixX3d& v, const Eigen::MatrixX3i& triangles,
                        std::vector<NearestBones>& nearest) {
  const auto n = static_cast<int>(nearest.size());
  // Each vertex's neighbours along triangle edges (an edge twice where two triangles share it).
  std::vector<int> first(static_cast<std::size_t>(n) + 1, 0);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) first[triangles(t, k) + 1] += 2;
  }
  for (int i = 0; i < n; ++i) first[i + 1] += first[i];
  std::vector<int> neighbours(static_cast<std::size_t>(first[n]));
  std::vector<int> filled(first.begin(), first.end() - 1);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int i = triangles(t, k);
      neighbours[filled[i]++] = triangles(t, (k + 1) % 3);
      neighbours[filled[i]++] = triangles(t, (k + 2) % 3);
    }
  }
  std::vector<double> way(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<int> from(static_cast<std::size_t>(n), -1);
  using Step = std::pair<double, int>;  // way so far, vertex
  std::priority_queue<Step, std::vector<Step>, std::greater<>> queue;
  // Dijkstra from the seen vertices that border unseen ones.
  for (int i = 0; i < n; ++i) {
    if (!nearest[i].seen) continue;
    for (int e = first[i]; e < first[i + 1]; ++e) {
      if (!nearest[neighbours[e]].seen) {
        way[i] = 0.0;
        from[i] = i;
        queue.emplace(0.0, i);
        break;
      }
    }
  }
  while (!queue.empty()) {
    const auto [w, i] = queue.top();
    queue.pop();
    if (w > way[i]) continue;
    for (int e = first[i]; e < first[i + 1]; ++e) {
      const int j = neighbours[e];
      if (nearest[j].seen) continue;
      const double next = w + (v.row(i) - v.row(j)).norm();
      if (next < way[j]) {
        way[j] = next;
        from[j] = from[i];
        queue.emplace(next, j);
      }
    }
  }
  int reached = 0;
  for (int i = 0; i < n; ++i) {
    if (nearest[i].seen || from[i] < 0) continue;
    const NearestBones& seen = nearest[from[i]];
    NearestBones& near = nearest[i];
    near.bone = seen.bone;
    near.share = seen.share;
    near.count = seen.count;
    near.distance = seen.distance + way[i];
    near.reached = true;
    ++reached;
  }
  return reached;
}

}  // namespace posable::rigging
