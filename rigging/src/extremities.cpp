#include "extremities.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "union_find.h"

namespace posable::rigging {

std::vector<Extremity> extremities(const PreparedMesh& mesh,
                                   const std::vector<std::array<int, 2>>& pairs,
                                   const std::vector<double>& half_width,
                                   const Eigen::VectorXd& area, const ExtremityOptions& options) {
  const auto n = static_cast<int>(mesh.positions.rows());
  if (n == 0) return {};
  // Adjacency in compressed rows, with the length of each pair.
  std::vector<int> first(static_cast<std::size_t>(n) + 1, 0);
  for (const auto& [a, b] : pairs) {
    ++first[static_cast<std::size_t>(a) + 1];
    ++first[static_cast<std::size_t>(b) + 1];
  }
  for (int v = 0; v < n; ++v) first[v + 1] += first[v];
  std::vector<int> other(static_cast<std::size_t>(first[n]));
  std::vector<double> length(other.size());
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (const auto& [a, b] : pairs) {
      const double d = (mesh.positions.row(a) - mesh.positions.row(b)).norm();
      other[fill[a]] = b;
      length[fill[a]++] = d;
      other[fill[b]] = a;
      length[fill[b]++] = d;
    }
  }

  // Connected groups, their centroids and bounding boxes.
  UnionFind groups(n);
  for (const auto& [a, b] : pairs) groups.unite(a, b);
  std::vector<int> group_of(static_cast<std::size_t>(n));
  std::vector<int> id(static_cast<std::size_t>(n), -1);
  int group_count = 0;
  for (int v = 0; v < n; ++v) {
    const int root = groups.find(v);
    if (id[root] < 0) id[root] = group_count++;
    group_of[v] = id[root];
  }
  const auto groups_size = static_cast<std::size_t>(group_count);
  std::vector<Eigen::Vector3d> centroid(groups_size, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> lo(groups_size,
                                  Eigen::Vector3d::Constant(std::numeric_limits<double>::max()));
  std::vector<Eigen::Vector3d> hi(groups_size, -lo[0]);
  std::vector<int> size(groups_size, 0);
  for (int v = 0; v < n; ++v) {
    const int g = group_of[v];
    const Eigen::Vector3d p = mesh.positions.row(v);
    centroid[g] += p;
    lo[g] = lo[g].cwiseMin(p);
    hi[g] = hi[g].cwiseMax(p);
    ++size[g];
  }
  std::vector<int> seed(groups_size, -1);
  std::vector<double> seed_d2(groups_size, std::numeric_limits<double>::infinity());
  for (int v = 0; v < n; ++v) {
    const int g = group_of[v];
    const double d2 = (mesh.positions.row(v).transpose() - centroid[g] / size[g]).squaredNorm();
    if (d2 < seed_d2[g]) {
      seed_d2[g] = d2;
      seed[g] = v;
    }
  }

  // Distance along the pairs from each group's middle.
  std::vector<double> distance(static_cast<std::size_t>(n),
                               std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> frontier;
  for (const int s : seed) {
    distance[s] = 0.0;
    frontier.emplace(0.0, s);
  }
  while (!frontier.empty()) {
    const auto [d, v] = frontier.top();
    frontier.pop();
    if (d > distance[v]) continue;
    for (int k = first[v]; k < first[v + 1]; ++k) {
      const double through = d + length[k];
      const int u = other[k];
      if (through < distance[u]) {
        distance[u] = through;
        frontier.emplace(through, u);
      }
    }
  }

  // Maxima by persistence: vertices enter farthest first; a vertex whose entered neighbours
  // belong to different regions joins them, and every region but the one whose maximum is
  // farthest ends there, its maximum a tip if it stood that far above the join, and that far
  // for the mean half width of the region (what stood out with it): a limb's end is long for
  // its width, a bump on a broad back (the fox's) or the crown of a round head is not.
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) order[v] = v;
  const auto farther = [&](int a, int b) {
    return distance[a] != distance[b] ? distance[a] > distance[b] : a < b;
  };
  std::sort(order.begin(), order.end(), farther);
  UnionFind regions(n);
  std::vector<int> peak(static_cast<std::size_t>(n), -1);  // per region root: its maximum
  std::vector<char> entered(static_cast<std::size_t>(n), 0);
  std::vector<double> region_area(static_cast<std::size_t>(n), 0.0);   // per region root
  std::vector<double> region_width(static_cast<std::size_t>(n), 0.0);  // area times half width
  struct Peak {
    double persistence;
    int vertex;
  };
  std::vector<Peak> peaks;
  for (const int v : order) {
    entered[v] = 1;
    peak[v] = v;
    region_area[v] = area(v);
    region_width[v] = area(v) * half_width[static_cast<std::size_t>(v)];
    const int g = group_of[v];
    const double needed = options.min_prominence * (hi[g] - lo[g]).norm();
    for (int k = first[v]; k < first[v + 1]; ++k) {
      const int u = other[k];
      if (!entered[u]) continue;
      const int ru = regions.find(u);
      const int rv = regions.find(v);
      if (ru == rv) continue;
      const int pu = peak[ru];
      const int pv = peak[rv];
      const int higher = farther(pu, pv) ? pu : pv;
      const int lower = higher == pu ? pv : pu;
      const double persistence = distance[lower] - distance[v];
      const int ended = lower == pu ? ru : rv;
      const double width =
          region_area[ended] > 0.0 ? region_width[ended] / region_area[ended] : 0.0;
      if (persistence >= needed && persistence >= options.min_length * width) {
        peaks.push_back({persistence, lower});
      }
      regions.unite(ru, rv);
      const int joined = regions.find(v);
      const int other_root = joined == ru ? rv : ru;
      region_area[joined] += region_area[other_root];
      region_width[joined] += region_width[other_root];
      peak[joined] = higher;
    }
  }
  // The farthest point of each group is a tip when it stands out from the middle.
  for (int v = 0; v < n; ++v) {
    if (regions.find(v) != v) continue;
    const int g = group_of[v];
    if (distance[peak[v]] >= options.min_prominence * (hi[g] - lo[g]).norm()) {
      peaks.push_back({distance[peak[v]], peak[v]});
    }
  }
  // Tips close to a more prominent one are the toes of one foot: the foot's tip stands for them.
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) {
    return a.persistence != b.persistence ? a.persistence > b.persistence : a.vertex < b.vertex;
  });
  std::vector<Extremity> tips;
  for (const Peak& p : peaks) {
    const int g = group_of[p.vertex];
    const double diagonal = (hi[g] - lo[g]).norm();
    const double apart = options.min_separation * diagonal;
    const Eigen::Vector3d at = mesh.positions.row(p.vertex);
    const bool near = std::any_of(tips.begin(), tips.end(), [&](const Extremity& t) {
      return group_of[t.vertex] == g &&
             (mesh.positions.row(t.vertex).transpose() - at).norm() < apart;
    });
    if (!near) tips.push_back({p.vertex, p.persistence / diagonal});
  }
  std::sort(tips.begin(), tips.end(),
            [](const Extremity& a, const Extremity& b) { return a.vertex < b.vertex; });
  return tips;
}

}  // namespace posable::rigging
