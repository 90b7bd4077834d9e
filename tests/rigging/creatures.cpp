#include "creatures.h"

#include <rigging/prepare.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>

namespace posable::rigging::test {
namespace {

// A capsule whose radius changes linearly from `ra` at `a` to `rb` at `b`.
struct Cone {
  Eigen::Vector3d a, b;
  double ra, rb;
};

// Distance-like function of a tapered capsule: distance to the axis point a point projects to,
// less the radius there. Its zero set is the capsule; that is all the polygonizer needs.
double cone_field(const Cone& c, const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = c.b - c.a;
  const double t = std::clamp((p - c.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (c.a + t * ab)).norm() - (c.ra + t * (c.rb - c.ra));
}

// Polynomial smooth minimum: blends two fields within `k` of each other, so limbs meet the
// body in a fillet rather than a crease.
double smooth_min(double x, double y, double k) {
  const double h = std::max(k - std::abs(x - y), 0.0) / k;
  return std::min(x, y) - 0.25 * h * h * k;
}

struct Body {
  std::vector<Cone> cones;
  double blend = 0.05;
  [[nodiscard]] double field(const Eigen::Vector3d& p) const {
    double f = std::numeric_limits<double>::infinity();
    for (const Cone& c : cones) {
      const double g = cone_field(c, p);
      f = std::isinf(f) ? g : smooth_min(f, g, blend);
    }
    return f;
  }
};

// The zero set of a field on a grid of spacing `h`, as a surface net: one vertex per grid cube
// the surface crosses (the mean of the crossings on the cube's edges), one quad (two triangles)
// per grid edge the surface crosses, joining the four cubes around it. Closed wherever limbs are
// a few cells thick.
Shape polygonize(const Body& body, double h) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Cone& c : body.cones) {
    const double r = std::max(c.ra, c.rb) + 2.0 * h + body.blend;
    lo = lo.cwiseMin(c.a.cwiseMin(c.b) - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(c.a.cwiseMax(c.b) + Eigen::Vector3d::Constant(r));
  }
  const Eigen::Vector3i n = ((hi - lo) / h).array().ceil().cast<int>() + 1;
  const auto index = [&](int i, int j, int k) {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(n.x()) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(n.y()) * k);
  };
  const auto point = [&](int i, int j, int k) {
    return Eigen::Vector3d(lo.x() + i * h, lo.y() + j * h, lo.z() + k * h);
  };
  std::vector<double> value(static_cast<std::size_t>(n.x()) * n.y() * n.z());
  for (int k = 0; k < n.z(); ++k) {
    for (int j = 0; j < n.y(); ++j) {
      for (int i = 0; i < n.x(); ++i) {
        double f = body.field(point(i, j, k));
        if (std::abs(f) < 1e-9 * h) f = 1e-9 * h;  // no grid point exactly on the surface
        value[index(i, j, k)] = f;
      }
    }
  }
  Shape s;
  // The vertex of each crossed cube, by the index of its lowest corner.
  std::unordered_map<std::size_t, std::uint32_t> cube_vertex;
  for (int k = 0; k + 1 < n.z(); ++k) {
    for (int j = 0; j + 1 < n.y(); ++j) {
      for (int i = 0; i + 1 < n.x(); ++i) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int crossings = 0;
        for (int c = 0; c < 8; ++c) {
          for (int axis = 0; axis < 3; ++axis) {
            if (c & (1 << axis)) continue;  // edges from corners whose bit is clear
            const int d = c | (1 << axis);
            const Eigen::Vector3i a(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
            const Eigen::Vector3i b(i + (d & 1), j + ((d >> 1) & 1), k + ((d >> 2) & 1));
            const double fa = value[index(a.x(), a.y(), a.z())];
            const double fb = value[index(b.x(), b.y(), b.z())];
            if ((fa < 0) == (fb < 0)) continue;
            const Eigen::Vector3d pa = point(a.x(), a.y(), a.z());
            const Eigen::Vector3d pb = point(b.x(), b.y(), b.z());
            sum += pa + (fa / (fa - fb)) * (pb - pa);
            ++crossings;
          }
        }
        if (crossings == 0) continue;
        cube_vertex.emplace(index(i, j, k), static_cast<std::uint32_t>(s.vertex_count()));
        const Eigen::Vector3d p = sum / crossings;
        for (int d = 0; d < 3; ++d) s.positions.push_back(static_cast<float>(p[d]));
      }
    }
  }
  const auto quad = [&](std::array<Eigen::Vector3i, 4> cubes, bool flip) {
    std::array<std::uint32_t, 4> v{};
    for (int q = 0; q < 4; ++q) {
      const Eigen::Vector3i& c = cubes[q];
      v[q] = cube_vertex.at(index(c.x(), c.y(), c.z()));
    }
    if (flip) std::swap(v[1], v[3]);
    s.triangles.insert(s.triangles.end(), {v[0], v[1], v[2], v[0], v[2], v[3]});
  };
  for (int k = 1; k + 1 < n.z(); ++k) {
    for (int j = 1; j + 1 < n.y(); ++j) {
      for (int i = 1; i + 1 < n.x(); ++i) {
        const bool inside = value[index(i, j, k)] < 0;
        // The quads of the grid edges leaving (i, j, k) along +x, +y and +z, counter-clockwise
        // about the axis, so they face along it when the lower end is inside.
        if (inside != (value[index(i + 1, j, k)] < 0)) {
          quad({{{i, j - 1, k - 1}, {i, j, k - 1}, {i, j, k}, {i, j - 1, k}}}, !inside);
        }
        if (inside != (value[index(i, j + 1, k)] < 0)) {
          quad({{{i - 1, j, k - 1}, {i - 1, j, k}, {i, j, k}, {i, j, k - 1}}}, !inside);
        }
        if (inside != (value[index(i, j, k + 1)] < 0)) {
          quad({{{i - 1, j - 1, k}, {i, j - 1, k}, {i, j, k}, {i - 1, j, k}}}, !inside);
        }
      }
    }
  }
  return s;
}

void push(Shape& s, const Eigen::Vector3d& p) {
  for (int d = 0; d < 3; ++d) s.positions.push_back(static_cast<float>(p[d]));
}

// A closed cylinder from `a` to `b` with flat caps.
Shape rod(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int rings,
          int segments) {
  Shape s;
  const Eigen::Vector3d axis = (b - a).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal();
  const Eigen::Vector3d w = axis.cross(u);
  for (int r = 0; r <= rings; ++r) {
    const Eigen::Vector3d c = a + (b - a) * (static_cast<double>(r) / rings);
    for (int k = 0; k < segments; ++k) {
      const double t = 2.0 * std::numbers::pi * k / segments;
      push(s, c + radius * (std::cos(t) * u + std::sin(t) * w));
    }
  }
  const auto at = [&](int r, int k) {
    return static_cast<std::uint32_t>(r * segments + (k % segments));
  };
  for (int r = 0; r < rings; ++r) {
    for (int k = 0; k < segments; ++k) {
      s.triangles.insert(s.triangles.end(), {at(r, k), at(r, k + 1), at(r + 1, k + 1)});
      s.triangles.insert(s.triangles.end(), {at(r, k), at(r + 1, k + 1), at(r + 1, k)});
    }
  }
  push(s, a);
  push(s, b);
  const auto first = static_cast<std::uint32_t>(s.vertex_count() - 2);
  for (int k = 0; k < segments; ++k) {
    s.triangles.insert(s.triangles.end(), {first, at(0, k + 1), at(0, k)});
    s.triangles.insert(s.triangles.end(), {first + 1, at(rings, k), at(rings, k + 1)});
  }
  return s;
}

// An axis-aligned box with each face split into a grid of about `h` squares, so the heat
// equation has vertices to work with.
Shape fine_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double h) {
  Shape s;
  const Eigen::Vector3d size = hi - lo;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = std::max(1, static_cast<int>(std::round(size[u] / h)));
    const int nv = std::max(1, static_cast<int>(std::round(size[v] / h)));
    for (int side = 0; side < 2; ++side) {
      const auto first = static_cast<std::uint32_t>(s.vertex_count());
      for (int j = 0; j <= nv; ++j) {
        for (int i = 0; i <= nu; ++i) {
          Eigen::Vector3d p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[u] = lo[u] + size[u] * i / nu;
          p[v] = lo[v] + size[v] * j / nv;
          push(s, p);
        }
      }
      const auto at = [&](int i, int j) {
        return first + static_cast<std::uint32_t>(j * (nu + 1) + i);
      };
      for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
          // Outward normal is +axis on side 1: (u, v) is right-handed with axis.
          if (side) {
            s.triangles.insert(s.triangles.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            s.triangles.insert(s.triangles.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
          } else {
            s.triangles.insert(s.triangles.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j)});
            s.triangles.insert(s.triangles.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1)});
          }
        }
      }
    }
  }
  return s;
}

// The far end of a cone's cap: where a limb ends.
Eigen::Vector3d tip_of(const Cone& c) { return c.b + c.rb * (c.b - c.a).normalized(); }

}  // namespace

int nearest_vertex(const Shape& shape, const Eigen::Vector3d& p) {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int v = 0; v < shape.vertex_count(); ++v) {
    const double d = (shape.vertex(v) - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = v;
    }
  }
  return best;
}

std::vector<Eigen::Vector3d> geodesic_tips(const Shape& shape, double radius, double min_reach,
                                           double min_part) {
  const PrepareResult prepared = prepare_mesh(shape.positions, shape.triangles);
  if (!prepared.ok()) return {};
  const PreparedMesh& m = prepared.mesh;
  const auto n = static_cast<int>(m.positions.rows());
  std::vector<std::vector<std::pair<int, double>>> adjacent(static_cast<std::size_t>(n));
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = m.triangles(t, k), b = m.triangles(t, (k + 1) % 3);
      const double d = (m.positions.row(a) - m.positions.row(b)).norm();
      adjacent[a].emplace_back(b, d);
      adjacent[b].emplace_back(a, d);
    }
  }
  // Distance along the surface from each part's middle: the vertex nearest its centroid.
  std::vector<Eigen::Vector3d> centroid(static_cast<std::size_t>(m.part_count),
                                        Eigen::Vector3d::Zero());
  std::vector<int> size(static_cast<std::size_t>(m.part_count), 0);
  for (int v = 0; v < n; ++v) {
    centroid[m.part_of[v]] += m.positions.row(v).transpose();
    ++size[m.part_of[v]];
  }
  std::vector<int> seed(static_cast<std::size_t>(m.part_count), -1);
  for (int v = 0; v < n; ++v) {
    const int p = m.part_of[v];
    const Eigen::Vector3d c = centroid[p] / size[p];
    if (seed[p] < 0 || (m.positions.row(v).transpose() - c).norm() <
                           (m.positions.row(seed[p]).transpose() - c).norm()) {
      seed[p] = v;
    }
  }
  std::vector<double> g(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::vector<Item> heap;
  for (int s : seed) {
    g[s] = 0.0;
    heap.emplace_back(0.0, s);
  }
  std::make_heap(heap.begin(), heap.end(), std::greater<>{});
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), std::greater<>{});
    const auto [d, v] = heap.back();
    heap.pop_back();
    if (d > g[v]) continue;
    for (const auto& [u, w] : adjacent[v]) {
      if (d + w < g[u]) {
        g[u] = d + w;
        heap.emplace_back(g[u], u);
        std::push_heap(heap.begin(), heap.end(), std::greater<>{});
      }
    }
  }
  // Farthest first; a vertex is a tip when no vertex already seen (all at least as far) lies
  // within the radius.
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) order[v] = v;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return g[a] > g[b]; });
  std::unordered_map<std::int64_t, std::vector<int>> cells;  // of side `radius`
  const auto cell = [&](const Eigen::Vector3d& p) {
    return ((p / radius).array().floor().cast<std::int64_t>() + 1024).eval();
  };
  const auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return (x << 42) | (y << 21) | z;
  };
  std::vector<Eigen::Vector3d> tips;
  for (int v : order) {
    if (!(g[v] >= min_reach)) break;
    const Eigen::Vector3d p = m.positions.row(v);
    const auto c = cell(p);
    bool near = false;
    for (int dx = -1; dx <= 1 && !near; ++dx) {
      for (int dy = -1; dy <= 1 && !near; ++dy) {
        for (int dz = -1; dz <= 1 && !near; ++dz) {
          const auto it = cells.find(key(c.x() + dx, c.y() + dy, c.z() + dz));
          if (it == cells.end()) continue;
          for (int u : it->second) {
            if ((m.positions.row(u).transpose() - p).norm() < radius) {
              near = true;
              break;
            }
          }
        }
      }
    }
    if (!near && size[m.part_of[v]] >= min_part * n) tips.push_back(m.to_input(p));
    cells[key(c.x(), c.y(), c.z())].push_back(v);
  }
  return tips;
}

Creature biped_with_tiny_arms() {
  Body b;
  b.blend = 0.06;
  const Eigen::Vector3d hip(0, 1.0, 0), chest(0.45, 1.12, 0), neck(0.7, 1.35, 0);
  b.cones.push_back({hip, chest, 0.26, 0.2});
  b.cones.push_back({chest, neck, 0.15, 0.12});
  const Cone head{{0.68, 1.42, 0}, {1.02, 1.36, 0}, 0.14, 0.07};
  b.cones.push_back(head);
  b.cones.push_back({hip, {-0.7, 0.98, 0}, 0.22, 0.11});
  const Cone tail{{-0.7, 0.98, 0}, {-1.5, 0.92, 0}, 0.11, 0.012};
  b.cones.push_back(tail);
  Creature c;
  c.name = "biped with tiny arms";
  c.tips = {tip_of(head), tip_of(tail)};
  c.tip_names = {"head", "tail"};
  for (double side : {1.0, -1.0}) {
    const auto at = [&](double x, double y, double z) { return Eigen::Vector3d(x, y, side * z); };
    b.cones.push_back({at(0.02, 0.95, 0.14), at(0.1, 0.55, 0.2), 0.13, 0.08});
    b.cones.push_back({at(0.1, 0.55, 0.2), at(-0.04, 0.15, 0.2), 0.075, 0.05});
    const Cone foot{at(-0.04, 0.12, 0.2), at(0.18, 0.05, 0.2), 0.05, 0.035};
    b.cones.push_back(foot);
    b.cones.push_back({at(0.52, 1.02, 0.12), at(0.6, 0.9, 0.16), 0.045, 0.038});
    const Cone hand{at(0.6, 0.9, 0.16), at(0.7, 0.93, 0.17), 0.038, 0.03};
    b.cones.push_back(hand);
    c.tips.push_back(tip_of(foot));
    c.tips.push_back(tip_of(hand));
    c.tip_names.push_back(side > 0 ? "left foot" : "right foot");
    c.tip_names.push_back(side > 0 ? "left hand" : "right hand");
  }
  c.shape = polygonize(b, 0.022);
  return c;
}

Creature horned_quadruped() {
  Body b;
  b.blend = 0.06;
  const Eigen::Vector3d rump(-0.45, 0.75, 0), shoulder(0.4, 0.8, 0);
  b.cones.push_back({rump, shoulder, 0.22, 0.24});
  b.cones.push_back({shoulder, {0.7, 1.05, 0}, 0.16, 0.12});
  const Cone snout{{0.72, 1.1, 0}, {1.0, 0.98, 0}, 0.12, 0.07};
  b.cones.push_back(snout);
  b.cones.push_back({{-0.6, 0.82, 0}, {-0.95, 0.6, 0}, 0.06, 0.03});
  const Cone tail{{-0.95, 0.6, 0}, {-1.1, 0.3, 0}, 0.03, 0.01};
  b.cones.push_back(tail);
  Creature c;
  c.name = "horned quadruped";
  c.tips = {tip_of(snout), tip_of(tail)};
  c.tip_names = {"snout", "tail"};
  for (double side : {1.0, -1.0}) {
    const auto at = [&](double x, double y, double z) { return Eigen::Vector3d(x, y, side * z); };
    for (double x : {-0.45, 0.4}) {
      b.cones.push_back({at(x, 0.7, 0.13), at(x + 0.03, 0.35, 0.14), 0.1, 0.065});
      const Cone leg{at(x + 0.03, 0.35, 0.14), at(x, 0.04, 0.14), 0.065, 0.045};
      b.cones.push_back(leg);
      c.tips.push_back(tip_of(leg));
      c.tip_names.push_back(std::string(side > 0 ? "left " : "right ") +
                            (x > 0 ? "fore foot" : "hind foot"));
    }
    const Cone horn{at(0.7, 1.18, 0.07), at(0.62, 1.45, 0.16), 0.035, 0.008};
    b.cones.push_back(horn);
    c.tips.push_back(tip_of(horn));
    c.tip_names.push_back(side > 0 ? "left horn" : "right horn");
  }
  c.shape = polygonize(b, 0.02);
  return c;
}

Creature insect() {
  Body b;
  b.blend = 0.04;
  const Cone head{{0.3, 0.45, 0}, {0.48, 0.45, 0}, 0.09, 0.07};
  const Cone abdomen{{-0.15, 0.45, 0}, {-0.75, 0.5, 0}, 0.16, 0.05};
  b.cones.push_back({{-0.15, 0.45, 0}, {0.3, 0.45, 0}, 0.11, 0.09});
  b.cones.push_back(head);
  b.cones.push_back(abdomen);
  Creature c;
  c.name = "insect";
  c.tips = {tip_of(head), tip_of(abdomen)};
  c.tip_names = {"head", "abdomen"};
  for (double side : {1.0, -1.0}) {
    const auto at = [&](double x, double y, double z) { return Eigen::Vector3d(x, y, side * z); };
    for (double x : {-0.1, 0.08, 0.26}) {
      const double spread = (x - 0.08) * 1.6;  // fore legs reach forward, hind legs back
      const Eigen::Vector3d knee = at(x + spread * 0.5, 0.62, 0.38);
      b.cones.push_back({at(x, 0.45, 0.08), knee, 0.04, 0.03});
      const Cone leg{knee, at(x + spread, 0.03, 0.62), 0.03, 0.02};
      b.cones.push_back(leg);
      c.tips.push_back(tip_of(leg));
      c.tip_names.push_back(std::string(side > 0 ? "left " : "right ") + "leg " +
                            std::to_string(static_cast<int>(std::round((x + 0.1) / 0.18)) + 1));
    }
  }
  c.shape = polygonize(b, 0.016);
  return c;
}

Creature octopus() {
  Body b;
  b.blend = 0.08;
  b.cones.push_back({{0, 0.3, 0}, {0, 0.75, 0.05}, 0.24, 0.2});
  Creature c;
  c.name = "octopus";
  for (int k = 0; k < 8; ++k) {
    const double t = 2.0 * std::numbers::pi * (k + 0.5) / 8;
    const Eigen::Vector3d out(std::cos(t), 0, std::sin(t));
    const Eigen::Vector3d side(-std::sin(t), 0, std::cos(t));
    const Eigen::Vector3d a = Eigen::Vector3d(0, 0.22, 0) + 0.12 * out;
    const Eigen::Vector3d m = Eigen::Vector3d(0, 0.06, 0) + 0.45 * out + 0.05 * side;
    const Eigen::Vector3d e = Eigen::Vector3d(0, 0.1, 0) + 0.8 * out + 0.18 * side;
    b.cones.push_back({a, m, 0.075, 0.045});
    const Cone arm{m, e, 0.045, 0.012};
    b.cones.push_back(arm);
    c.tips.push_back(tip_of(arm));
    c.tip_names.push_back("arm " + std::to_string(k + 1));
  }
  c.shape = polygonize(b, 0.018);
  return c;
}

Creature three_legged_stool() {
  Creature c;
  c.name = "three-legged stool";
  const double seat_y = 0.45;
  c.shape = rod({0, seat_y, 0}, {0, seat_y + 0.045, 0}, 0.2, 3, 48);
  for (int k = 0; k < 3; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 3;
    const Eigen::Vector3d dir(std::cos(t), 0, std::sin(t));
    const Eigen::Vector3d top = Eigen::Vector3d(0, seat_y + 0.02, 0) + 0.13 * dir;
    const Eigen::Vector3d foot = 0.24 * dir;
    c.shape.append(rod(top, foot, 0.018, 24, 12));
    c.tips.push_back(foot);
    c.tip_names.push_back("foot " + std::to_string(k + 1));
  }
  return c;
}

Creature table() {
  Creature c;
  c.name = "table";
  c.shape = fine_box({-0.6, 0.72, -0.4}, {0.6, 0.77, 0.4}, 0.05);
  for (double x : {-0.55, 0.5}) {
    for (double z : {-0.35, 0.3}) {
      c.shape.append(fine_box({x, 0, z}, {x + 0.05, 0.72, z + 0.05}, 0.05));
      c.tips.emplace_back(x + 0.025, 0, z + 0.025);
      c.tip_names.push_back("foot " + std::to_string(c.tips.size()));
    }
  }
  return c;
}

Creature chair() {
  Creature c;
  c.name = "chair";
  c.shape = fine_box({-0.22, 0.43, -0.22}, {0.22, 0.47, 0.22}, 0.03);
  for (double x : {-0.21, 0.17}) {
    for (double z : {-0.21, 0.17}) {
      c.shape.append(fine_box({x, 0, z}, {x + 0.04, 0.43, z + 0.04}, 0.03));
      c.tips.emplace_back(x + 0.02, 0, z + 0.02);
      c.tip_names.push_back("foot " + std::to_string(c.tips.size()));
    }
    c.shape.append(fine_box({x, 0.47, -0.21}, {x + 0.04, 0.9, -0.17}, 0.03));
  }
  c.shape.append(fine_box({-0.21, 0.9, -0.21}, {0.21, 0.98, -0.17}, 0.03));
  c.tips.emplace_back(0, 0.98, -0.19);
  c.tip_names.push_back("top of the back");
  return c;
}

std::vector<Creature> all_creatures() {
  return {biped_with_tiny_arms(),
          horned_quadruped(),
          insect(),
          octopus(),
          three_legged_stool(),
          table(),
          chair()};
}

}  // namespace posable::rigging::test
