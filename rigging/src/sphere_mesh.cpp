#include <rigging/sphere_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

#include <Eigen/Geometry>

#include "extremities.h"
#include "huge_pages.h"
#include "parallel.h"
#include "point_grid.h"
#include "ray_scene.h"
#include "sphere_mesh_internal.h"
#include "union_find.h"

namespace posable::rigging {
namespace {

// A sphere being collapsed: the quadric of every surface cell merged into it so far.
struct Node {
  SphereQuadric quadric;
  double area = 0.0;
  double width_area = 0.0;      // sum of area * local half width over the merged vertices
  int tips = 0;                 // tips of protrusions among the merged vertices
  int tip_term = -1;            // index of the merged tips' quadric, -1 where none
  double tip_prominence = 0.0;  // of the most prominent tip merged, 0 if none
  Eigen::Vector3d tip_at = Eigen::Vector3d::Zero();  // where that tip is
  std::vector<int> neighbors;
};

// A queued collapse. The sphere is not stored: while both versions hold, the quadrics it came
// from are unchanged, so the collapse that is finally applied recomputes exactly the same sphere,
// and the queue (which holds several stale entries per live one) stays small.
struct Candidate {
  double cost;
  int a, b;  // a < b
  unsigned version_a, version_b;
};

// Cost first, then the pair: a total order on the pairs that are live, so the collapses come out
// in one order however the queue is laid out.
bool earlier(const Candidate& x, const Candidate& y) {
  if (x.cost != y.cost) return x.cost < y.cost;
  if (x.a != y.a) return x.a < y.a;
  return x.b < y.b;
}

// A 4-ary min-heap of candidates under earlier(). Four children share a cache line or two, so a
// pop touches about half the lines of a binary heap's: the queue holds a few hundred thousand
// entries on a large mesh, more than the caches.
class CandidateHeap {
 public:
  void reserve(std::size_t n) { items_.reserve(n); }
  [[nodiscard]] bool empty() const { return items_.empty(); }
  [[nodiscard]] std::size_t size() const { return items_.size(); }

  // Takes `items` in any order and arranges them into a heap in linear time.
  void assign(std::vector<Candidate>&& items) {
    items_ = std::move(items);
    heapify();
  }

  void push(const Candidate& c) {
    items_.push_back(c);
    sift_up(items_.size() - 1, c);
  }

  // The hole left at the top goes down to a leaf along the earliest children, and the last entry
  // rises from there: the last entry belongs near the bottom, so this takes about a third fewer
  // comparisons than sinking it from the top.
  Candidate pop() {
    const Candidate top = items_.front();
    const Candidate last = items_.back();
    items_.pop_back();
    const std::size_t n = items_.size();
    if (n == 0) return top;
    std::size_t hole = 0;
    for (std::size_t child; (child = earliest_child(hole)) < n; hole = child) {
      items_[hole] = items_[child];
    }
    sift_up(hole, last);
    return top;
  }

  // Drops the entries `stale` says are dead and rebuilds the heap from the rest.
  template <class Stale>
  void drop(Stale&& stale) {
    std::erase_if(items_, stale);
    heapify();
  }

 private:
  void heapify() {
    if (items_.size() < 2) return;
    for (std::size_t i = (items_.size() - 2) / 4 + 1; i-- > 0;) sift_down(i, items_[i]);
  }

  // Places `c` at `hole` or above it.
  void sift_up(std::size_t hole, const Candidate c) {
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / 4;
      if (!earlier(c, items_[parent])) break;
      items_[hole] = items_[parent];
      hole = parent;
    }
    items_[hole] = c;
  }

  // The earliest of the children of `hole`, or the size of the heap where it has none.
  [[nodiscard]] std::size_t earliest_child(std::size_t hole) const {
    const std::size_t n = items_.size();
    const std::size_t first = 4 * hole + 1;
    if (first >= n) return n;
    std::size_t best = first;
    const std::size_t end = std::min(first + 4, n);
    for (std::size_t k = first + 1; k < end; ++k) {
      if (earlier(items_[k], items_[best])) best = k;
    }
    return best;
  }

  // Places `c` at `hole` or below it.
  void sift_down(std::size_t hole, const Candidate c) {
    const std::size_t n = items_.size();
    for (std::size_t child; (child = earliest_child(hole)) < n && earlier(items_[child], c);
         hole = child) {
      items_[hole] = items_[child];
    }
    items_[hole] = c;
  }

  std::vector<Candidate> items_;
};

// The radius of the largest ball inside the shape that touches the surface at each vertex, or
// +inf where the rays leave an open surface. A ball of radius r tangent at p meets a ray leaving p
// at angle a from the inward normal after 2 r cos(a), and nothing of the shape may come sooner, so
// r <= t / (2 cos(a)) for every ray; the minimum over the normal and a cone of rays around it
// estimates r without being fooled, as the normal's chord alone is, at the pole of a long shape.
// No sphere should be wider than this, and its centre, r along the inward normal, is where a
// sphere touching the surface here would sit.
std::vector<double> local_half_widths(const PreparedMesh& mesh, const Eigen::MatrixX3d& normals,
                                      const RayScene& rays, int threads) {
  constexpr int cone_rays = 6;
  constexpr double cone_angle = 0.6;  // radians from the inward normal
  constexpr int grain = 512;          // vertices per chunk
  const double inf = std::numeric_limits<double>::infinity();
  const auto count = static_cast<int>(mesh.positions.rows());
  std::vector<double> widths(static_cast<std::size_t>(count), inf);
  // The cone's directions in the frame of the normal, the same for every vertex.
  std::array<Eigen::Vector3d, cone_rays> cone;
  for (int k = 0; k < cone_rays; ++k) {
    const double phi = 2.0 * 3.14159265358979323846 * k / cone_rays;
    cone[k] = {std::cos(phi), std::sin(phi), 0.0};
  }
  // A cone ray bounds the width only where it hits before 2 r cos(a) for the smallest r so far,
  // so it looks no further (and a hair more, against rounding): the minimum is the one over
  // whole rays, and the traversal stops early.
  const double cone_factor = 2.0 * std::cos(cone_angle);
  const double reach = 1.0 + 1e-9;
  parallel_chunks(count, grain, threads, [&](int, int begin, int end) {
    for (int v = begin; v < end; ++v) {
      const Eigen::Vector3d n = normals.row(v);
      if (!(n.squaredNorm() > 0.0)) continue;
      const Eigen::Vector3d p = mesh.positions.row(v);
      const Eigen::Vector3d u = n.unitOrthogonal();
      const Eigen::Vector3d w = n.cross(u);
      double best = 0.5 * rays.first_hit(p, -n, 1e-6, inf);
      for (const Eigen::Vector3d& c : cone) {
        const Eigen::Vector3d d =
            (-std::cos(cone_angle) * n + std::sin(cone_angle) * (c.x() * u + c.y() * w))
                .normalized();
        const double t = rays.first_hit(p, d, 1e-6, best * cone_factor * reach);
        best = std::min(best, t / cone_factor);
      }
      widths[v] = best;
    }
  });
  return widths;
}

// Where a width ray leaves an open surface, the sheet is taken to be this thick (relative to the
// bounding-box diagonal), or as thick as its part where the part is smaller.
constexpr double open_half_width = 0.02;

// Half the bounding-box diagonal of each vertex's part.
std::vector<double> part_half_diagonals(const PreparedMesh& mesh) {
  std::vector<Eigen::Vector3d> lo(
      static_cast<std::size_t>(mesh.part_count),
      Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()));
  std::vector<Eigen::Vector3d> hi(lo.size(), -lo[0]);
  for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v) {
    const int p = mesh.part_of[v];
    lo[p] = lo[p].cwiseMin(mesh.positions.row(v).transpose());
    hi[p] = hi[p].cwiseMax(mesh.positions.row(v).transpose());
  }
  std::vector<double> out(static_cast<std::size_t>(mesh.positions.rows()));
  for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v) {
    const int p = mesh.part_of[v];
    out[v] = 0.5 * (hi[p] - lo[p]).norm();
  }
  return out;
}

// Groups of parts still apart after the vertex bridges join where the gap between them is small
// next to the smaller group (a hand floating beside an arm, a wheel under a body), nearest gaps
// first; groups far apart for their size (two separate objects) stay apart. Gaps are measured on
// at most max_samples vertices per group.
void join_near_groups(const PreparedMesh& mesh, std::vector<std::array<int, 2>>& pairs,
                      std::vector<std::array<int, 2>>& bridges) {
  constexpr double relative_gap = 0.5;
  constexpr std::size_t max_samples = 1500;
  const auto n = static_cast<int>(mesh.positions.rows());
  UnionFind groups(n);
  for (const auto& [a, b] : pairs) groups.unite(a, b);
  std::vector<int> id(static_cast<std::size_t>(n), -1);
  std::vector<std::vector<int>> members;
  for (int v = 0; v < n; ++v) {
    const int root = groups.find(v);
    if (id[root] < 0) {
      id[root] = static_cast<int>(members.size());
      members.emplace_back();
    }
    members[id[root]].push_back(v);
  }
  if (members.size() < 2) return;

  struct Group {
    std::vector<int> samples;
    Eigen::Vector3d lo, hi;
    double size;
  };
  std::vector<Group> info;
  for (const std::vector<int>& m : members) {
    Group g;
    const std::size_t stride = std::max<std::size_t>(1, m.size() / max_samples);
    for (std::size_t i = 0; i < m.size(); i += stride) g.samples.push_back(m[i]);
    g.lo = g.hi = mesh.positions.row(m[0]).transpose();
    for (int v : m) {
      g.lo = g.lo.cwiseMin(mesh.positions.row(v).transpose());
      g.hi = g.hi.cwiseMax(mesh.positions.row(v).transpose());
    }
    g.size = (g.hi - g.lo).norm();
    info.push_back(std::move(g));
  }
  struct Gap {
    double distance;
    int a, b;  // vertices
    int ga, gb;
  };
  std::vector<Gap> gaps;
  for (std::size_t i = 0; i < info.size(); ++i) {
    for (std::size_t j = i + 1; j < info.size(); ++j) {
      const double limit = relative_gap * std::min(info[i].size, info[j].size);
      const Eigen::Vector3d box_gap =
          (info[i].lo - info[j].hi).cwiseMax(info[j].lo - info[i].hi).cwiseMax(0.0);
      if (box_gap.norm() > limit) continue;
      Gap best{std::numeric_limits<double>::infinity(), -1, -1, static_cast<int>(i),
               static_cast<int>(j)};
      for (int a : info[i].samples) {
        for (int b : info[j].samples) {
          const double d = (mesh.positions.row(a) - mesh.positions.row(b)).norm();
          if (d < best.distance) best = {d, a, b, best.ga, best.gb};
        }
      }
      if (best.distance <= limit) gaps.push_back(best);
    }
  }
  std::sort(gaps.begin(), gaps.end(), [](const Gap& x, const Gap& y) {
    return std::tie(x.distance, x.ga, x.gb) < std::tie(y.distance, y.ga, y.gb);
  });
  UnionFind joined(static_cast<int>(info.size()));
  for (const Gap& g : gaps) {
    if (!joined.unite(g.ga, g.gb)) continue;
    const std::array<int, 2> e{std::min(g.a, g.b), std::max(g.a, g.b)};
    pairs.push_back(e);
    bridges.push_back(e);
  }
}

// Sorts pairs of vertices below `n` (first < second) and removes repeats: a counting sort by the
// first, then each first's few seconds sorted, which is far cheaper than sorting them all.
void sort_unique(std::vector<std::array<int, 2>>& pairs, int n) {
  std::vector<int> first(static_cast<std::size_t>(n) + 1, 0);
  for (const auto& [a, b] : pairs) ++first[static_cast<std::size_t>(a) + 1];
  for (int v = 0; v < n; ++v) first[v + 1] += first[v];
  std::vector<int> second(pairs.size());
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (const auto& [a, b] : pairs) second[fill[a]++] = b;
  }
  pairs.clear();
  for (int v = 0; v < n; ++v) {
    const auto begin = second.begin() + first[v];
    const auto end = second.begin() + first[v + 1];
    std::sort(begin, end);
    for (auto i = begin; i != end; ++i) {
      if (i == begin || *i != *(i - 1)) pairs.push_back({v, *i});
    }
  }
}

// The vertices of the largest part and those of the rest, each with a grid of their own: a
// vertex looks for a bridge only among other parts' vertices, and a ball of `distance` around
// one of the largest part's (most of a scan's vertices, with holes and crumbs beside it) holds
// hundreds of its own part's and seldom any other's.
struct PartGrids {
  PartGrids(const PreparedMesh& mesh, double distance) {
    std::vector<int> size(static_cast<std::size_t>(mesh.part_count), 0);
    for (const int p : mesh.part_of) ++size[p];
    largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
    for (int v = 0; v < static_cast<int>(mesh.part_of.size()); ++v) {
      (mesh.part_of[v] == largest ? in_largest : in_rest).push_back(v);
    }
    const auto rows = [&](const std::vector<int>& of) {
      Eigen::MatrixX3d points(static_cast<Eigen::Index>(of.size()), 3);
      for (std::size_t i = 0; i < of.size(); ++i) points.row(i) = mesh.positions.row(of[i]);
      return points;
    };
    largest_points = rows(in_largest);
    rest_points = rows(in_rest);
    largest_grid.emplace(largest_points, distance);
    rest_grid.emplace(rest_points, distance);
  }
  PartGrids(const PartGrids&) = delete;  // the grids refer to the points
  PartGrids& operator=(const PartGrids&) = delete;

  // Calls f(vertex, squared distance) for every vertex within `distance` of p that lies in
  // another part than `part`.
  template <class F>
  void for_each_near_other(const Eigen::Vector3d& p, int part, double distance,
                           const std::vector<int>& part_of, F&& f) const {
    if (part != largest) {
      largest_grid->for_each_near(p, distance, [&](int i, double d2) { f(in_largest[i], d2); });
    }
    rest_grid->for_each_near(p, distance, [&](int i, double d2) {
      if (part_of[in_rest[i]] != part) f(in_rest[i], d2);
    });
  }

  int largest = 0;
  std::vector<int> in_largest, in_rest;
  Eigen::MatrixX3d largest_points, rest_points;
  std::optional<PointGrid> largest_grid, rest_grid;
};

// Mesh edges plus, for every vertex, its nearest vertex in another part within `distance`.
std::vector<std::array<int, 2>> candidate_pairs(const PreparedMesh& mesh, double distance,
                                                int& bridges) {
  const auto n = static_cast<int>(mesh.positions.rows());
  std::vector<std::array<int, 2>> pairs = mesh.edges;
  bridges = 0;
  if (mesh.part_count < 2 || distance <= 0.0) return pairs;

  const PartGrids grids(mesh, distance);
  std::vector<std::array<int, 2>> extra;
  for (int v = 0; v < n; ++v) {
    int best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    grids.for_each_near_other(mesh.positions.row(v).transpose(), mesh.part_of[v], distance,
                              mesh.part_of, [&](int u, double d2) {
                                if (d2 < best_d2 || (d2 == best_d2 && u < best)) {
                                  best = u;
                                  best_d2 = d2;
                                }
                              });
    if (best >= 0) extra.push_back({std::min(v, best), std::max(v, best)});
  }
  pairs.insert(pairs.end(), extra.begin(), extra.end());
  join_near_groups(mesh, pairs, extra);
  std::sort(extra.begin(), extra.end());
  extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
  bridges = static_cast<int>(extra.size());
  sort_unique(pairs, n);
  return pairs;
}

class Collapser {
 public:
  Collapser(std::vector<Node> nodes, std::vector<SphereQuadric> tip_terms,
            const SphereMeshOptions& options)
      : nodes_(std::move(nodes)),
        version_(nodes_.size(), 0u),
        tip_terms_(std::move(tip_terms)),
        tip_weight_(options.tip_weight),
        tip_protection_(options.tip_protection),
        tip_spread_(options.tip_spread),
        junction_width_(options.junction_width),
        junction_(nodes_.size(), 0) {
    // Only a neighbour of a tip can be a junction.
    for (const Node& node : nodes_) {
      if (node.tips == 0) continue;
      for (int k : node.neighbors) junction_[k] = is_junction(nodes_[k]);
    }
  }

  // Queues every candidate at once: their costs are independent, so they are computed in
  // parallel, and the heap is built in linear time. The order collapses come out in is the same
  // as pushing them one by one, since no two live entries compare equal.
  void push_all(const std::vector<std::array<int, 2>>& pairs, int threads) {
    constexpr int grain = 4096;
    const auto count = static_cast<int>(pairs.size());
    // Room for the growth the sweeps in collapse_next() allow, so that the queue never grows.
    std::vector<Candidate> all;
    reserve_on_huge_pages(all, pairs.size() + pairs.size() / 4 + 1025);
    all.resize(pairs.size());
    std::vector<char> valid(pairs.size(), 0);
    parallel_chunks(count, grain, threads, [&](int, int begin, int end) {
      for (int k = begin; k < end; ++k) valid[k] = evaluate(pairs[k][0], pairs[k][1], all[k]);
    });
    std::size_t kept = 0;
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (valid[k]) all[kept++] = all[k];
    }
    all.resize(kept);
    queue_.assign(std::move(all));
    compacted_size_ = queue_.size();
  }

  void push(int a, int b) {
    Candidate c{};
    if (!evaluate(a, b, c)) return;
    queue_.push(c);
  }

  // Pops the cheapest valid candidate and applies it; false when none is left.
  bool collapse_next(CollapseStep& step) {
    // Every collapse leaves the entries of its two spheres stale. Popping them one by one costs a
    // walk down the heap each (most pops were of stale entries); sweeping them out whenever the
    // queue has grown by a quarter since the last sweep is far cheaper, and changes nothing that
    // comes out of it, since the live entries keep their order.
    if (queue_.size() > compacted_size_ + compacted_size_ / 4 + 1024) {
      queue_.drop([this](const Candidate& c) { return stale(c); });
      compacted_size_ = queue_.size();
    }
    while (!queue_.empty()) {
      const Candidate c = queue_.pop();
      if (stale(c)) continue;
      const Sphere sphere = merged_sphere(nodes_[c.a], nodes_[c.b]).first;
      const bool tipped = nodes_[c.a].tips > 0 || nodes_[c.b].tips > 0;
      merge(c.a, c.b);
      step = {c.a, c.b, sphere, c.cost};
      junction_[c.a] = is_junction(nodes_[c.a]);
      for (int k : nodes_[c.a].neighbors) push(c.a, k);
      // Only a merge of a tip's sphere changes which of its neighbours touch enough tips to be
      // junctions; one that became or stopped being one has its merges costed again.
      if (tipped && junction_width_ > 0.0) {
        for (int k : nodes_[c.a].neighbors) {
          if (is_junction(nodes_[k]) == static_cast<bool>(junction_[k])) continue;
          junction_[k] = static_cast<char>(!junction_[k]);
          ++version_[k];
          for (int j : nodes_[k].neighbors) push(k, j);
        }
      }
      return true;
    }
    return false;
  }

  [[nodiscard]] std::vector<Node>& nodes() { return nodes_; }

 private:
  // The optimal sphere of two merged nodes and its quadric error. Where they hold tips, the tips'
  // planes weigh tip_weight_ times the merged patch's area: the sphere keeps touching the limb's
  // end, and a limb cannot merge into the body it joins without that weight times the limb's
  // length squared.
  [[nodiscard]] std::pair<Sphere, double> merged_sphere(const Node& na, const Node& nb) const {
    SphereQuadric q = na.quadric;
    q += nb.quadric;
    if (na.tip_term >= 0 || nb.tip_term >= 0) {
      SphereQuadric tips;
      if (na.tip_term >= 0) tips += tip_terms_[na.tip_term];
      if (nb.tip_term >= 0) tips += tip_terms_[nb.tip_term];
      q += tips.scaled(tip_weight_ * (na.area + nb.area));
    }
    // The radius is bounded by the merged patch's mean local half width.
    const double bound = (na.width_area + nb.width_area) / (na.area + nb.area);
    const Sphere s = optimal_sphere(q, bound);
    return {s, q.evaluate(s)};
  }

  // A sphere that holds no tip and touches at least three that do is where limbs meet (a trunk,
  // a head that carries horns).
  [[nodiscard]] bool is_junction(const Node& node) const {
    if (node.tips > 0) return false;
    int touching = 0;
    for (int k : node.neighbors) touching += nodes_[k].tips > 0 ? 1 : 0;
    return touching >= 3;
  }

  // The queue entry for collapsing a and b; false if the merged sphere is not finite.
  bool evaluate(int a, int b, Candidate& out) const {
    if (a > b) std::swap(a, b);
    const Node& na = nodes_[a];
    const Node& nb = nodes_[b];
    const auto [s, error] = merged_sphere(na, nb);
    if (!std::isfinite(error) || !s.center.allFinite() || !std::isfinite(s.radius)) return false;
    // Joining two tips' spheres loses a protrusion a person wants a handle on: it comes later,
    // and later still the farther apart the tips are for the width of the patch they would
    // share: two tips within a limb's width are one end of it, two tips many widths apart are
    // two limbs (a head and a hip, two feet), and a sphere holding both stands for neither.
    double cost = error;
    if (na.tips > 0 && nb.tips > 0) {
      cost *= tip_protection_;
      const double width = (na.width_area + nb.width_area) / (na.area + nb.area);
      if (tip_spread_ > 0.0 && width > 0.0) {
        const double apart = (na.tip_at - nb.tip_at).norm() / (tip_spread_ * width);
        cost *= std::max(1.0, apart * apart);
      }
    }
    // A junction merging into one limb's tip sphere gives that limb's handle to the body the
    // limbs meet in: it comes later by the square of how many times wider the junction is than
    // junction_width_ times the tip's sphere, where that is above 1. A limb's own segments touch
    // its tip's sphere and the body's at most, and merge into the tip freely.
    if (junction_width_ > 0.0 && (na.tips > 0) != (nb.tips > 0) && junction_[na.tips > 0 ? b : a]) {
      const Node& body = na.tips > 0 ? nb : na;
      const Node& limb = na.tips > 0 ? na : nb;
      const double wider =
          (body.width_area * limb.area) / (junction_width_ * limb.width_area * body.area);
      if (std::isfinite(wider)) cost *= std::max(1.0, wider * wider);
    }
    out = {std::max(cost, 0.0), a, b, version_[a], version_[b]};
    return true;
  }

  // An entry is stale once either sphere changed or went (both bump their version), so the
  // versions alone, in a small array of their own, decide it without touching the nodes.
  [[nodiscard]] bool stale(const Candidate& c) const {
    return version_[c.a] != c.version_a || version_[c.b] != c.version_b;
  }

  void merge(int keep, int gone) {
    Node& a = nodes_[keep];
    Node& b = nodes_[gone];
    a.quadric += b.quadric;
    a.area += b.area;
    a.width_area += b.width_area;
    a.tips += b.tips;
    if (b.tip_prominence > a.tip_prominence) {
      a.tip_prominence = b.tip_prominence;
      a.tip_at = b.tip_at;
    }
    if (b.tip_term >= 0) {
      if (a.tip_term >= 0) {
        tip_terms_[a.tip_term] += tip_terms_[b.tip_term];
      } else {
        a.tip_term = b.tip_term;
      }
    }
    ++version_[keep];
    ++version_[gone];
    std::erase(a.neighbors, gone);
    for (int k : b.neighbors) {
      if (k == keep) continue;
      auto& nk = nodes_[k].neighbors;
      std::erase(nk, gone);
      if (std::find(nk.begin(), nk.end(), keep) == nk.end()) nk.push_back(keep);
      if (std::find(a.neighbors.begin(), a.neighbors.end(), k) == a.neighbors.end()) {
        a.neighbors.push_back(k);
      }
    }
    b.neighbors.clear();
    b.neighbors.shrink_to_fit();
  }

  std::vector<Node> nodes_;
  std::vector<unsigned> version_;         // per node, bumped when it changes or is merged away
  std::vector<SphereQuadric> tip_terms_;  // per group of merged tips: their planes, weight 1 each
  double tip_weight_;
  double tip_protection_;
  double tip_spread_;
  double junction_width_;
  std::vector<char> junction_;  // per node: is_junction() when its entries were last costed
  CandidateHeap queue_;
  std::size_t compacted_size_ = 0;  // queue size after the last dropping of stale entries
};

}  // namespace

CollapseHistory build_collapse_history(const PreparedMesh& mesh, const SphereMeshOptions& options,
                                       const Progress& progress) {
  const RayScene rays(mesh.positions, mesh.triangles);
  if (!rays.ok()) {
    CollapseHistory failed;
    failed.error = rays.error();
    return failed;
  }
  return build_collapse_history(mesh, rays, options, progress);
}

CollapseHistory build_collapse_history(const PreparedMesh& mesh, const RayScene& rays,
                                       const SphereMeshOptions& options, const Progress& progress) {
  const int threads = resolve_threads(options.threads);
  const auto start = std::chrono::steady_clock::now();
  CollapseHistory history;
  const auto n = static_cast<int>(mesh.positions.rows());
  Eigen::MatrixX3d normals;
  Eigen::VectorXd areas;
  vertex_normals_and_areas(mesh.positions, mesh.triangles, normals, areas);

  const std::vector<double> widths = local_half_widths(mesh, normals, rays, threads);
  const std::vector<double> part_size = part_half_diagonals(mesh);
  const auto widths_done = std::chrono::steady_clock::now();
  history.candidates = candidate_pairs(mesh, options.bridge_distance, history.bridges);
  // The tips of protrusions (see Collapser::merged_sphere for what they weigh).
  ExtremityOptions extremity;
  extremity.min_prominence = options.tip_prominence;
  extremity.min_separation = options.tip_separation;
  extremity.min_length = options.tip_length;
  std::vector<double> half_width(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    half_width[v] = std::isfinite(widths[v]) ? widths[v] : std::min(part_size[v], open_half_width);
  }
  for (const Extremity& e : extremities(mesh, history.candidates, half_width, areas, extremity)) {
    history.tips.push_back(e.vertex);
    history.tip_prominence.push_back(e.prominence);
  }
  const auto tips_done = std::chrono::steady_clock::now();

  std::vector<Node> nodes = vector_on_huge_pages<Node>(static_cast<std::size_t>(n));
  for (const auto& [a, b] : history.candidates) {
    nodes[a].neighbors.push_back(b);
    nodes[b].neighbors.push_back(a);
  }
  // Each tip's planes, of total weight 1, kept apart from the node's quadric: the collapse weighs
  // them by the area of the patch that holds the tip.
  std::vector<SphereQuadric> tip_terms;
  for (std::size_t t = 0; t < history.tips.size(); ++t) {
    const int v = history.tips[t];
    nodes[v].tips = 1;
    nodes[v].tip_prominence = history.tip_prominence[t];
    nodes[v].tip_at = mesh.positions.row(v).transpose();
    if (options.tip_weight > 0.0) {
      nodes[v].tip_term = static_cast<int>(tip_terms.size());
      tip_terms.emplace_back();
    }
  }
  // Each vertex's quadric: a third of every incident triangle's plane quadric, area-weighted; a
  // tip's own term takes the triangle's share of the tip's area.
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d a = mesh.positions.row(mesh.triangles(t, 0));
    const Eigen::Vector3d b = mesh.positions.row(mesh.triangles(t, 1));
    const Eigen::Vector3d c = mesh.positions.row(mesh.triangles(t, 2));
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double area = 0.5 * cross.norm();
    if (!(area > 0.0)) continue;
    const Eigen::Vector3d normal = cross.normalized();
    const SphereQuadric q = SphereQuadric::plane(a, normal, area / 3.0);
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(t, k);
      nodes[v].quadric += q;
      if (nodes[v].tip_term >= 0) {
        tip_terms[nodes[v].tip_term] += SphereQuadric::plane(a, normal, area / 3.0 / areas(v));
      }
    }
  }
  // Each vertex also pulls its sphere gently towards the middle of its inner chord (the medial
  // point below it), weighted by its area: the planes alone leave a sphere free to slide along a
  // cylinder or to shrink onto a strip of surface, and the pull settles that the way a medial
  // axis would. Open surfaces pull towards the surface itself.
  history.initial.resize(static_cast<std::size_t>(n));
  history.medial.resize(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    Node& node = nodes[v];
    const Eigen::Vector3d p = mesh.positions.row(v);
    const bool closed = std::isfinite(widths[v]);
    const double depth = closed ? widths[v] : 0.0;
    const Sphere medial{p - depth * normals.row(v).transpose(), depth};
    history.medial[v] =
        closed ? medial.center : Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    node.quadric += SphereQuadric::pull(medial, options.regularization * areas(v));
    node.area = areas(v);
    node.width_area = areas(v) * half_width[v];
    history.initial[v] = {p, 0.0};
  }
  const auto quadrics_done = std::chrono::steady_clock::now();
  const auto seconds = [](auto from, auto to) {
    return std::chrono::duration<double>(to - from).count();
  };
  history.width_seconds = seconds(start, widths_done) + seconds(tips_done, quadrics_done);

  Collapser collapser(std::move(nodes), std::move(tip_terms), options);
  collapser.push_all(history.candidates, threads);
  const int target = std::max(options.stop_at, 1);
  reserve_on_huge_pages(history.steps, static_cast<std::size_t>(std::max(n - target, 0)));
  CollapseStep step;
  for (int alive = n; alive > target && collapser.collapse_next(step); --alive) {
    history.steps.push_back(step);
    if (progress && (history.steps.size() & 1023u) == 0 &&
        !progress(static_cast<double>(history.steps.size()) / std::max(n - target, 1))) {
      history.cancelled = true;
      break;
    }
  }
  history.collapse_seconds =
      seconds(widths_done, tips_done) + seconds(quadrics_done, std::chrono::steady_clock::now());
  return history;
}

SphereMesh sphere_mesh_at(const CollapseHistory& history, int count) {
  const int n = history.max_count();
  count = std::clamp(count, history.min_count(), n);
  const auto applied = static_cast<std::size_t>(n - count);
  std::vector<Sphere> spheres = history.initial;
  std::vector<char> removed(static_cast<std::size_t>(n), 0);
  std::vector<int> into(static_cast<std::size_t>(n), -1);
  for (std::size_t s = 0; s < applied; ++s) {
    const CollapseStep& step = history.steps[s];
    spheres[step.kept] = step.sphere;
    removed[step.removed] = 1;
    into[step.removed] = step.kept;
  }
  // Resolve each vertex to the sphere that survives at this level.
  std::vector<int> survivor(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    int s = v;
    while (removed[s]) s = into[s];
    for (int u = v; removed[u] && u != s;) {  // compress the chain
      const int next = into[u];
      into[u] = s;
      u = next;
    }
    survivor[v] = s;
  }
  SphereMesh out;
  std::vector<int> compact(static_cast<std::size_t>(n), -1);
  for (int v = 0; v < n; ++v) {
    if (removed[v]) continue;
    compact[v] = static_cast<int>(out.spheres.size());
    out.spheres.push_back(spheres[v]);
  }
  out.sphere_of.resize(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) out.sphere_of[v] = compact[survivor[v]];
  for (const auto& [a, b] : history.candidates) {
    const int sa = out.sphere_of[a];
    const int sb = out.sphere_of[b];
    if (sa != sb) out.edges.push_back({std::min(sa, sb), std::max(sa, sb)});
  }
  std::sort(out.edges.begin(), out.edges.end());
  out.edges.erase(std::unique(out.edges.begin(), out.edges.end()), out.edges.end());
  out.tip_prominence.assign(out.spheres.size(), 0.0);
  for (std::size_t t = 0; t < history.tips.size(); ++t) {
    double& held = out.tip_prominence[out.sphere_of[history.tips[t]]];
    held = std::max(held, history.tip_prominence[t]);
  }
  return out;
}

}  // namespace posable::rigging
