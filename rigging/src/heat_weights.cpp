#include <rigging/heat_weights.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

#include <Eigen/Geometry>
#include <iostream>  // Eigen's METIS support reports through std::cerr

#include <Eigen/MetisSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "ray_scene.h"

namespace posable::rigging {
namespace {

// Cotangent stiffness matrix: positive semi-definite, rows sum to zero.
Eigen::SparseMatrix<double> cotangent_stiffness(const Eigen::MatrixX3d& v,
                                                const Eigen::MatrixX3i& f) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(12 * f.rows() + v.rows()));
  for (Eigen::Index t = 0; t < f.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int i = f(t, (k + 1) % 3);
      const int j = f(t, (k + 2) % 3);
      const Eigen::Vector3d a = v.row(i) - v.row(f(t, k));
      const Eigen::Vector3d b = v.row(j) - v.row(f(t, k));
      const double sine = a.cross(b).norm();
      // Slivers would put huge entries into the matrix; their cotangent is capped.
      const double cot = std::clamp(a.dot(b) / std::max(sine, 1e-300), -1e4, 1e4);
      const double w = 0.5 * cot;
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
    }
  }
  for (Eigen::Index i = 0; i < v.rows(); ++i) entries.emplace_back(i, i, 0.0);
  Eigen::SparseMatrix<double> stiffness(v.rows(), v.rows());
  stiffness.setFromTriplets(entries.begin(), entries.end());
  return stiffness;
}

// Solves L Lᵀ x = b for a block of right-hand sides stored row by row (one row per vertex), so
// that each entry of the factor is read once per block and applied to all columns at once.
// `x` holds the permuted right-hand sides on entry and the permuted solutions on return.
template <int Width>
using RowBlock = Eigen::Matrix<double, Eigen::Dynamic, Width, Eigen::RowMajor>;

template <int Width>
void solve_block(const Eigen::SparseMatrix<double>& factor, RowBlock<Width>& x) {
  const auto n = factor.cols();
  const int* outer = factor.outerIndexPtr();
  const int* inner = factor.innerIndexPtr();
  const double* value = factor.valuePtr();
  for (Eigen::Index j = 0; j < n; ++j) {  // L y = b, column by column
    const int first = outer[j];
    x.row(j) /= value[first];              // the diagonal comes first in each column
    for (int p = first + 1; p < outer[j + 1]; ++p) x.row(inner[p]) -= value[p] * x.row(j);
  }
  for (Eigen::Index j = n - 1; j >= 0; --j) {  // Lᵀ x = y
    const int first = outer[j];
    for (int p = first + 1; p < outer[j + 1]; ++p) x.row(j) -= value[p] * x.row(inner[p]);
    x.row(j) /= value[first];
  }
}

}  // namespace

struct HeatSolver::Impl {
  const PreparedMesh& mesh;
  HeatOptions options;
  Eigen::SparseMatrix<double> stiffness;
  Eigen::SparseMatrix<double> system;  // stiffness + M H, same pattern
  std::vector<Eigen::Index> diagonal;  // position of each diagonal entry in system's values
  Eigen::VectorXd areas;
  RayScene rays;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::MetisOrdering<int>> solver;

  Impl(const PreparedMesh& m, const HeatOptions& o)
      : mesh(m), options(o), rays(m.positions, m.triangles) {
    Eigen::MatrixX3d normals;
    vertex_normals_and_areas(m.positions, m.triangles, normals, areas);
    stiffness = cotangent_stiffness(m.positions, m.triangles);
    system = stiffness;
    system.makeCompressed();
    diagonal.resize(static_cast<std::size_t>(system.rows()));
    for (Eigen::Index c = 0; c < system.outerSize(); ++c) {
      for (Eigen::Index p = system.outerIndexPtr()[c]; p < system.outerIndexPtr()[c + 1]; ++p) {
        if (system.innerIndexPtr()[p] == c) diagonal[c] = p;
      }
    }
    solver.analyzePattern(system);
  }
};

HeatSolver::HeatSolver(const PreparedMesh& mesh, const HeatOptions& options)
    : impl_(std::make_unique<Impl>(mesh, options)) {}

HeatSolver::~HeatSolver() = default;

HeatWeights HeatSolver::solve(const std::vector<Sphere>& bones, const Progress& progress) {
  Impl& s = *impl_;
  HeatWeights out;
  const Eigen::MatrixX3d& v = s.mesh.positions;
  const auto n = static_cast<int>(v.rows());
  const auto b = static_cast<int>(bones.size());
  if (b == 0) {
    out.error = "no bones to weight";
    return out;
  }

  // Nearest visible bone of every vertex; ties share the vertex equally.
  const int tests = std::min(b, std::max(s.options.max_visibility_tests, 1));
  std::vector<int> order(static_cast<std::size_t>(b));
  std::vector<double> gap(static_cast<std::size_t>(b));
  std::vector<std::array<int, 4>> nearest(static_cast<std::size_t>(n));  // up to 4 tied bones
  std::vector<int> tied(static_cast<std::size_t>(n), 0);
  Eigen::VectorXd heat(n);
  std::vector<char> seen_vertex(static_cast<std::size_t>(n), 0);
  const auto visible = [&](const Eigen::Vector3d& p, int j) {
    const Eigen::Vector3d to = bones[j].center - p;
    const double length = to.norm();
    return length <= 1e-9 || !s.rays.occluded(p, to / length, 1e-5, length * (1.0 - 1e-6));
  };
  const auto gaps_to = [&](const Eigen::Vector3d& p) {
    int closest = 0;
    for (int j = 0; j < b; ++j) {
      gap[j] = (bones[j].center - p).norm() - bones[j].radius;
      if (gap[j] < gap[closest]) closest = j;
    }
    return closest;
  };
  // Most vertices see their closest bone, alone: one ray and no sorting. Those rays go to Embree
  // as one stream; the other vertices take the sorted search below.
  std::vector<int> closest_of(static_cast<std::size_t>(n));
  std::vector<int> segment_of(static_cast<std::size_t>(n), -1);
  std::vector<char> alone(static_cast<std::size_t>(n), 0);
  std::vector<RayScene::Segment> segments;
  segments.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = v.row(i);
    const int closest = gaps_to(p);
    closest_of[i] = closest;
    const double limit = gap[closest] + 1e-9;
    alone[i] = std::count_if(gap.begin(), gap.end(), [&](double g) { return g <= limit; }) == 1;
    const Eigen::Vector3d to = bones[closest].center - p;
    const double length = to.norm();
    if (alone[i] && length > 1e-9) {
      segment_of[i] = static_cast<int>(segments.size());
      segments.push_back({p, to / length, 1e-5, length * (1.0 - 1e-6)});
    }
  }
  std::vector<char> blocked;
  s.rays.occluded(segments, blocked);

  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = v.row(i);
    const int closest = closest_of[i];
    int count = 0;
    if (alone[i] && (segment_of[i] < 0 || !blocked[segment_of[i]])) {
      nearest[i][count++] = closest;
    } else {
      gaps_to(p);
      std::iota(order.begin(), order.end(), 0);
      std::partial_sort(order.begin(), order.begin() + tests, order.end(), [&](int x, int y) {
        return gap[x] < gap[y] || (gap[x] == gap[y] && x < y);
      });
      double found_gap = 0.0;
      for (int k = 0; k < tests; ++k) {
        const int j = order[k];
        if (count > 0 && gap[j] > found_gap + 1e-9) break;
        if (!visible(p, j)) continue;
        if (count == 0) found_gap = gap[j];
        if (count < 4) nearest[i][count++] = j;
      }
    }
    if (count == 0) {
      nearest[i][0] = closest;
      count = 1;
      ++out.stats.unseen_vertices;
    } else {
      seen_vertex[i] = 1;
    }
    tied[i] = count;
    const double d = std::max((bones[nearest[i][0]].center - p).norm(), s.options.min_distance);
    heat(i) = 1.0 / (d * d);
  }
  if (out.stats.unseen_vertices > 0) {
    std::vector<char> part_seen(static_cast<std::size_t>(s.mesh.part_count), 0);
    for (int i = 0; i < n; ++i) {
      if (seen_vertex[i]) part_seen[s.mesh.part_of[i]] = 1;
    }
    out.stats.unseen_parts =
        static_cast<int>(std::count(part_seen.begin(), part_seen.end(), char{0}));
  }
  if (progress && !progress(0.1)) {
    out.cancelled = true;
    return out;
  }

  // One factorization of L + M H serves every bone.
  const Eigen::VectorXd mh = s.areas.cwiseProduct(heat);
  double* values = s.system.valuePtr();
  const double* base = s.stiffness.valuePtr();
  std::copy(base, base + s.stiffness.nonZeros(), values);
  for (int i = 0; i < n; ++i) values[s.diagonal[i]] += mh(i);
  s.solver.factorize(s.system);
  if (s.solver.info() != Eigen::Success) {
    out.error = "the heat equation could not be factored (the mesh is too degenerate)";
    return out;
  }

  // Right-hand sides in blocks: the factor is traversed once per block rather than per bone, and
  // the dense block stays small next to the mesh. The last block is only as wide as it must be.
  out.weights.resize(n, b);
  const Eigen::SparseMatrix<double>& factor = s.solver.matrixL().nestedExpression();
  const auto& permutation = s.solver.permutationP();
  const auto solve_bones = [&](int first, auto& block) {
    const auto width = std::min<int>(static_cast<int>(block.cols()), b - first);
    block.setZero();
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < tied[i]; ++k) {
        const int j = nearest[i][k] - first;
        if (j >= 0 && j < width) block(permutation.indices()(i), j) = mh(i) / tied[i];
      }
    }
    solve_block(factor, block);
    for (int i = 0; i < n; ++i) {
      const auto row = block.row(permutation.indices()(i));
      for (int j = 0; j < width; ++j) {
        out.weights(i, first + j) = static_cast<float>(row(j));
        out.stats.min_weight = std::min(out.stats.min_weight, row(j));
      }
    }
    return width;
  };
  RowBlock<16> wide(n, 16);
  RowBlock<8> half(n, 8);
  RowBlock<4> quarter(n, 4);
  for (int first = 0; first < b;) {
    const int left = b - first;
    first += left > 8 ? solve_bones(first, wide)
                      : left > 4 ? solve_bones(first, half) : solve_bones(first, quarter);
    if (progress && !progress(0.1 + 0.9 * first / b)) {
      out.cancelled = true;
      return out;
    }
  }

  // Clamp the small negative values cotangent weights allow on obtuse triangles, then make every
  // row a partition of unity again.
  for (int i = 0; i < n; ++i) {
    double sum = 0.0;
    double clamped = 0.0;
    for (int j = 0; j < b; ++j) {
      const double x = out.weights(i, j);
      sum += x;
      clamped += std::max(x, 0.0);
    }
    out.stats.max_sum_error = std::max(out.stats.max_sum_error, std::abs(sum - 1.0));
    if (!(clamped > 0.0)) {  // cannot happen for an SPD solve, but never divide by zero
      out.weights.row(i).setZero();
      out.weights(i, nearest[i][0]) = 1.0f;
      continue;
    }
    for (int j = 0; j < b; ++j) {
      out.weights(i, j) = static_cast<float>(std::max<double>(out.weights(i, j), 0.0) / clamped);
    }
  }
  return out;
}

}  // namespace posable::rigging
