#include <rigging/prepare.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <tuple>

#include <Eigen/Geometry>

#include "point_grid.h"
#include "union_find.h"

namespace posable::rigging {
namespace {

std::string validate(std::span<const float> positions, std::span<const std::uint32_t> triangles) {
  if (positions.size() % 3 != 0) return "positions are not a multiple of 3 floats";
  if (triangles.size() % 3 != 0) return "triangle indices are not a multiple of 3";
  if (positions.empty()) return "the mesh has no vertices";
  if (triangles.empty()) return "the mesh has no triangles";
  const std::size_t n = positions.size() / 3;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!std::isfinite(positions[i])) {
      return "vertex " + std::to_string(i / 3) + " has a non-finite coordinate";
    }
  }
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    if (triangles[i] >= n) {
      return "triangle " + std::to_string(i / 3) + " refers to vertex " +
             std::to_string(triangles[i]) + " of " + std::to_string(n);
    }
  }
  return {};
}

}  // namespace

void vertex_normals_and_areas(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& triangles,
                              Eigen::MatrixX3d& normals, Eigen::VectorXd& areas) {
  normals.setZero(positions.rows(), 3);
  areas.setZero(positions.rows());
  for (int t = 0; t < triangles.rows(); ++t) {
    const Eigen::Vector3d a = positions.row(triangles(t, 0));
    const Eigen::Vector3d b = positions.row(triangles(t, 1));
    const Eigen::Vector3d c = positions.row(triangles(t, 2));
    const Eigen::Vector3d cross = (b - a).cross(c - a);  // length = twice the area
    for (int k = 0; k < 3; ++k) {
      normals.row(triangles(t, k)) += cross.transpose();
      areas(triangles(t, k)) += cross.norm() / 6.0;
    }
  }
  for (int i = 0; i < normals.rows(); ++i) {
    const double len = normals.row(i).norm();
    if (len > 0.0) normals.row(i) /= len;
  }
}

PrepareResult prepare_mesh(std::span<const float> positions,
                           std::span<const std::uint32_t> triangles,
                           const PrepareOptions& options) {
  PrepareResult result;
  result.error = validate(positions, triangles);
  if (!result.ok()) return result;
  PreparedMesh& mesh = result.mesh;
  PreparationReport& report = mesh.report;
  const int n = static_cast<int>(positions.size() / 3);
  const int m = static_cast<int>(triangles.size() / 3);
  report.input_vertices = n;
  report.input_triangles = m;

  // Normalize by the bounding box of the vertices that triangles use.
  Eigen::MatrixX3d input(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) input(i, k) = positions[3 * i + k];
  }
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  for (std::uint32_t v : triangles) used[v] = 1;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int i = 0; i < n; ++i) {
    if (!used[i]) continue;
    lo = lo.cwiseMin(input.row(i).transpose());
    hi = hi.cwiseMax(input.row(i).transpose());
  }
  const double diagonal = (hi - lo).norm();
  if (!(diagonal > 0.0) || !std::isfinite(diagonal)) {
    result.error = "all vertices of the mesh coincide";
    return result;
  }
  mesh.center = 0.5 * (lo + hi);
  mesh.scale = diagonal;
  report.scale = diagonal;
  const Eigen::MatrixX3d normalized = (input.rowwise() - mesh.center.transpose()) / diagonal;

  // Weld used vertices: each joins the group of the lowest-index earlier vertex within the
  // tolerance, so a group's position is that of its first vertex. The grid's cells are eight
  // tolerances wide: a ball whose radius is a cell always overlaps two cells on every axis (eight
  // lookups a vertex); one whose radius is an eighth of a cell does on an axis a quarter of the
  // time (about two lookups).
  const double tol = options.weld_tolerance;
  std::vector<int> weld(static_cast<std::size_t>(n), -1);
  std::vector<int> representatives;
  {
    PointGrid grid(normalized, 8.0 * std::max(tol, 1e-9));
    for (int i = 0; i < n; ++i) {
      if (!used[i]) continue;
      int target = i;
      grid.for_each_near(normalized.row(i).transpose(), tol, [&](int j, double) {
        if (j < target && used[j]) target = j;
      });
      if (target == i) {
        weld[i] = static_cast<int>(representatives.size());
        representatives.push_back(i);
      } else {
        weld[i] = weld[target];
      }
    }
  }

  // Clean triangles: drop repeated indices, zero area and duplicates (either orientation; the
  // first in input order stays). Duplicates are found by sorting the sorted index triples.
  std::vector<std::array<int, 3>> kept;
  kept.reserve(static_cast<std::size_t>(m));
  const double min_double_area = 1e-14;  // relative to a unit diagonal
  for (int t = 0; t < m; ++t) {
    std::array<int, 3> tri{};
    std::array<int, 3> orig{};
    for (int k = 0; k < 3; ++k) {
      orig[k] = static_cast<int>(triangles[3 * t + k]);
      tri[k] = weld[orig[static_cast<std::size_t>(k)]];
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      ++report.degenerate_triangles;
      continue;
    }
    const Eigen::Vector3d a = normalized.row(orig[0]);
    const Eigen::Vector3d b = normalized.row(orig[1]);
    const Eigen::Vector3d c = normalized.row(orig[2]);
    if ((b - a).cross(c - a).norm() <= min_double_area) {
      ++report.degenerate_triangles;
      continue;
    }
    kept.push_back(tri);
  }
  {
    // Sorted triples bucketed by their lowest vertex (a counting sort, in input order), then
    // each bucket's few sorted by the other two: equal triples end up side by side.
    std::vector<std::array<int, 3>> sorted(kept.size());
    std::vector<int> first(representatives.size() + 1, 0);
    for (std::size_t t = 0; t < kept.size(); ++t) {
      sorted[t] = kept[t];
      std::sort(sorted[t].begin(), sorted[t].end());
      ++first[static_cast<std::size_t>(sorted[t][0]) + 1];
    }
    for (std::size_t v = 0; v + 1 < first.size(); ++v) first[v + 1] += first[v];
    std::vector<int> order(kept.size());
    {
      std::vector<int> fill(first.begin(), first.end() - 1);
      for (std::size_t t = 0; t < kept.size(); ++t) {
        order[fill[sorted[t][0]]++] = static_cast<int>(t);
      }
    }
    std::vector<char> duplicate(kept.size(), 0);
    for (std::size_t v = 0; v + 1 < first.size(); ++v) {
      const auto begin = order.begin() + first[v];
      const auto end = order.begin() + first[v + 1];
      std::sort(begin, end, [&](int x, int y) {
        return std::tie(sorted[x][1], sorted[x][2], x) < std::tie(sorted[y][1], sorted[y][2], y);
      });
      for (auto k = begin; k != end && k + 1 != end; ++k) {
        if (sorted[*k] == sorted[*(k + 1)]) duplicate[*(k + 1)] = 1;
      }
    }
    std::size_t out = 0;
    for (std::size_t t = 0; t < kept.size(); ++t) {
      if (duplicate[t]) {
        ++report.duplicate_triangles;
      } else {
        kept[out++] = kept[t];
      }
    }
    kept.resize(out);
  }
  if (kept.empty()) {
    result.error = "the mesh has no triangle of positive area";
    return result;
  }

  // Keep only welded vertices that a kept triangle uses, renumbered in input order.
  const int welded_count = static_cast<int>(representatives.size());
  std::vector<int> compact(static_cast<std::size_t>(welded_count), -1);
  for (const auto& tri : kept)
    for (int v : tri) compact[v] = 0;
  int next = 0;
  for (int w = 0; w < welded_count; ++w) {
    if (compact[w] == 0) compact[w] = next++;
  }
  mesh.positions.resize(next, 3);
  for (int w = 0; w < welded_count; ++w) {
    const int c = compact[w];
    if (c >= 0) mesh.positions.row(c) = normalized.row(representatives[w]);
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t t = 0; t < kept.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      mesh.triangles(static_cast<Eigen::Index>(t), k) =
          compact[kept[t][static_cast<std::size_t>(k)]];
    }
  }

  // Every input vertex maps to a kept welded vertex; the rest take their nearest one.
  mesh.welded_of.assign(static_cast<std::size_t>(n), -1);
  std::unique_ptr<PointGrid> grid;
  for (int i = 0; i < n; ++i) {
    const int w = weld[i];
    const int c = w >= 0 ? compact[w] : -1;
    if (c >= 0) {
      mesh.welded_of[i] = c;
      continue;
    }
    if (!grid) grid = std::make_unique<PointGrid>(mesh.positions, 0.02);
    mesh.welded_of[i] = grid->nearest(normalized.row(i).transpose());
    ++report.unreferenced_vertices;
  }

  // Connected parts, the edges and their statistics. Edges are bucketed by their lower vertex (a
  // counting sort), so only each vertex's few higher neighbours need sorting before runs are
  // counted: far cheaper than sorting every edge, or a map, on large meshes.
  UnionFind parts(next);
  std::vector<int> first(static_cast<std::size_t>(next) + 1, 0);
  for (int t = 0; t < mesh.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles(t, k);
      const int b = mesh.triangles(t, (k + 1) % 3);
      parts.unite(a, b);
      ++first[static_cast<std::size_t>(std::min(a, b)) + 1];
    }
  }
  for (int v = 0; v < next; ++v) first[v + 1] += first[v];
  std::vector<int> higher(static_cast<std::size_t>(first[next]));
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (int t = 0; t < mesh.triangles.rows(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const int a = mesh.triangles(t, k);
        const int b = mesh.triangles(t, (k + 1) % 3);
        higher[fill[std::min(a, b)]++] = std::max(a, b);
      }
    }
  }
  // An edge of a closed surface is in two triangles: about half the half-edges.
  mesh.edges.reserve(higher.size() / 2 + 1);
  for (int v = 0; v < next; ++v) {
    const auto begin = higher.begin() + first[v];
    const auto end = higher.begin() + first[v + 1];
    std::sort(begin, end);
    for (auto i = begin; i != end;) {
      mesh.edges.push_back({v, *i});
      auto j = i;
      while (j != end && *j == *i) ++j;
      if (j - i == 1) ++report.boundary_edges;
      if (j - i > 2) ++report.non_manifold_edges;
      i = j;
    }
  }
  mesh.part_of.assign(static_cast<std::size_t>(next), -1);
  std::vector<int> part_id(static_cast<std::size_t>(next), -1);
  for (int v = 0; v < next; ++v) {
    const int root = parts.find(v);
    if (part_id[root] < 0) {
      part_id[root] = mesh.part_count++;
    }
    mesh.part_of[v] = part_id[root];
  }
  report.welded_vertices = next;
  report.triangles = static_cast<int>(mesh.triangles.rows());
  report.parts = mesh.part_count;
  return result;
}

}  // namespace posable::rigging
