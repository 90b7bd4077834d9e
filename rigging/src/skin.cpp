#include <rigging/skin.h>

#include <algorithm>
#include <cassert>

namespace posable::rigging {

// Heat reaches every vertex a little; weights below this do not count as influences.
constexpr float significant_weight = 1e-3f;

Skin4 top_four_skin(const WeightMatrix& weights, const std::vector<int>& welded_of,
                    WeightStats& stats) {
  assert(weights.cols() <= 65536);
  const auto n = static_cast<int>(weights.rows());
  const auto b = static_cast<int>(weights.cols());
  std::vector<std::array<std::uint16_t, 4>> joints(static_cast<std::size_t>(n));
  std::vector<std::array<float, 4>> top(static_cast<std::size_t>(n));
  double dropped_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    // Insertion into a sorted top 4; ties keep the lower joint index first.
    std::array<int, 4> id{0, 0, 0, 0};
    std::array<float, 4> w{0.0f, 0.0f, 0.0f, 0.0f};
    double total = 0.0;
    int significant = 0;
    for (int j = 0; j < b; ++j) {
      const float x = weights(i, j);
      total += x;
      if (x <= 0.0f) continue;
      if (x >= significant_weight) ++significant;
      if (x <= w[3]) continue;
      int k = 3;
      while (k > 0 && x > w[k - 1]) {
        w[k] = w[k - 1];
        id[k] = id[k - 1];
        --k;
      }
      w[k] = x;
      id[k] = j;
    }
    const double kept = static_cast<double>(w[0]) + w[1] + w[2] + w[3];
    const double dropped = total > 0.0 ? std::max(0.0, 1.0 - kept / total) : 0.0;
    stats.max_dropped = std::max(stats.max_dropped, dropped);
    dropped_sum += dropped;
    if (significant > 4) ++stats.vertices_with_more_than_4;
    for (int k = 0; k < 4; ++k) {
      top[i][k] = kept > 0.0 ? static_cast<float>(w[k] / kept) : (k == 0 ? 1.0f : 0.0f);
      // Unused slots point at the first joint with zero weight, as glTF expects.
      joints[i][k] = static_cast<std::uint16_t>(top[i][k] > 0.0f ? id[k] : 0);
    }
  }
  stats.mean_dropped = n > 0 ? dropped_sum / n : 0.0;

  Skin4 skin;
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
