#include "nearest_bones.h"

namespace posable::rigging {

int reach_along_surface(const Eigen::MatrixX3i& triangles, std::vector<NearestBones>& nearest) {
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
  // A flood from the seen vertices through the unseen ones.
  std::vector<int> front;
  for (int i = 0; i < n; ++i) {
    if (nearest[i].seen) front.push_back(i);
  }
  int reached = 0;
  while (!front.empty()) {
    const int i = front.back();
    front.pop_back();
    for (int e = first[i]; e < first[i + 1]; ++e) {
      NearestBones& near = nearest[neighbours[e]];
      if (near.seen || near.reached) continue;
      near.reached = true;
      ++reached;
      front.push_back(neighbours[e]);
    }
  }
  return reached;
}

}  // namespace posable::rigging
