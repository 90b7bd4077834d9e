#include <rigging/skin.h>

#include <algorithm>
#include <cassert>
#include <numeric>
#include <unordered_map>

#include "union_find.h"

namespace posable::rigging {

// Heat reaches every vertex a little; weights below this do not count as influences.
constexpr float significant_weight = 1e-3f;

Skin limited_skin(const WeightMatrix& weights, const Eigen::MatrixX3i& triangles,
                  const std::vector<int>& part_of, const std::vector<int>& welded_of,
                  WeightStats& stats) {
  assert(weights.cols() <= 65536);
  constexpr int k_max = max_influences;
  const auto n = static_cast<int>(weights.rows());
  const auto b = static_cast<int>(weights.cols());
  std::vector<std::array<int, k_max>> id(static_cast<std::size_t>(n));
  std::vector<SkinWeights> top(static_cast<std::size_t>(n));
  std::vector<double> total(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    // Insertion into a sorted top k; ties keep the lower joint index first.
    std::array<int, k_max>& ids = id[i];
    ids.fill(0);
    SkinWeights& w = top[i];
    w.fill(0.0f);
    int significant = 0;
    for (int j = 0; j < b; ++j) {
      const float x = weights(i, j);
      total[i] += x;
      if (x <= 0.0f) continue;
      if (x >= significant_weight) ++significant;
      if (x <= w[k_max - 1]) continue;
      int k = k_max - 1;
      while (k > 0 && x > w[k - 1]) {
        w[k] = w[k - 1];
        ids[k] = ids[k - 1];
        --k;
      }
      w[k] = x;
      ids[k] = j;
    }
    if (significant > 4) ++stats.vertices_with_more_than_4;
    if (significant > k_max) ++stats.vertices_over_limit;
  }

  // Each joint's region in one piece per part of the mesh: where a joint's small weight ranks
  // among a vertex's 8 largest only here and there, those islands are cut, and the piece that
  // holds the joint's largest weight in the part stays. Influence slots that share a joint across
  // an edge are joined.
  UnionFind pieces(n * k_max);
  const auto slot_of = [&](int v, int joint) {
    for (int k = 0; k < k_max; ++k) {
      if (top[v][k] > 0.0f && id[v][k] == joint) return k;
    }
    return -1;
  };
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int e = 0; e < 3; ++e) {
      const int a = triangles(t, e);
      const int c = triangles(t, (e + 1) % 3);
      for (int k = 0; k < k_max; ++k) {
        if (!(top[a][k] > 0.0f)) continue;
        const int m = slot_of(c, id[a][k]);
        if (m >= 0) pieces.unite(a * k_max + k, c * k_max + m);
      }
    }
  }
  // Each piece's largest weight, and each (joint, part)'s: a piece is kept when its largest
  // weight is at least island_share of the joint's largest in the part (a joint whose heat
  // cell is itself in two pieces keeps both).
  constexpr float island_share = 0.1f;
  std::vector<float> piece_weight(static_cast<std::size_t>(n) * k_max, 0.0f);
  std::unordered_map<std::int64_t, float> best;
  const auto key = [&](int joint, int v) {
    return static_cast<std::int64_t>(joint) * (static_cast<std::int64_t>(n) + 1) + part_of[v];
  };
  for (int v = 0; v < n; ++v) {
    for (int k = 0; k < k_max; ++k) {
      if (!(top[v][k] > 0.0f)) continue;
      float& p = piece_weight[static_cast<std::size_t>(pieces.find(v * k_max + k))];
      p = std::max(p, top[v][k]);
      float& q = best[key(id[v][k], v)];
      q = std::max(q, top[v][k]);
    }
  }

  std::vector<SkinJoints> joints(static_cast<std::size_t>(n));
  double dropped_sum = 0.0;
  for (int v = 0; v < n; ++v) {
    SkinWeights& w = top[v];
    std::array<int, k_max>& ids = id[v];
    for (int k = 0; k < k_max; ++k) {
      if (w[k] > 0.0f && piece_weight[static_cast<std::size_t>(pieces.find(v * k_max + k))] <
                             island_share * best.at(key(ids[k], v))) {
        w[k] = 0.0f;
      }
    }
    // Largest first again (a cut slot moves back), the order stable for equal weights.
    std::array<int, k_max> order{};
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return w[x] > w[y]; });
    SkinWeights sorted{};
    std::array<int, k_max> sorted_ids{};
    for (int k = 0; k < k_max; ++k) {
      sorted[k] = w[order[k]];
      sorted_ids[k] = ids[order[k]];
    }
    double kept = 0.0;
    for (const float x : sorted) kept += x;
    const double dropped = total[v] > 0.0 ? std::max(0.0, 1.0 - kept / total[v]) : 0.0;
    stats.max_dropped = std::max(stats.max_dropped, dropped);
    dropped_sum += dropped;
    for (int k = 0; k < k_max; ++k) {
      w[k] = kept > 0.0 ? static_cast<float>(sorted[k] / kept) : (k == 0 ? 1.0f : 0.0f);
      // Unused slots point at the first joint with zero weight, as glTF expects.
      joints[v][k] = static_cast<std::uint16_t>(w[k] > 0.0f ? sorted_ids[k] : 0);
    }
  }
  stats.mean_dropped = n > 0 ? dropped_sum / n : 0.0;

  Skin skin;
  skin.joints.resize(welded_of.size());
  skin.weights.resize(welded_of.size());
  for (std::size_t v = 0; v < welded_of.size(); ++v) {
    assert(welded_of[v] >= 0 && welded_of[v] < n);
    skin.joints[v] = joints[welded_of[v]];
    skin.weights[v] = top[welded_of[v]];
  }
  return skin;
}

}  // namespace posable::rigging
