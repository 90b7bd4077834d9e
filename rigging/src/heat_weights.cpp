#include <rigging/heat_weights.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>

#include <Eigen/Geometry>
#include <iostream>  // Eigen's METIS support reports through std::cerr

#include <Eigen/MetisSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "parallel.h"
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
  int threads = 1;
  Eigen::SparseMatrix<double> stiffness;
  Eigen::VectorXd areas;
  std::shared_ptr<const RayScene> rays;

  // What solve() changes: the system's values and the numeric factor (its pattern and ordering
  // come from the analysis in the constructor). One solve at a time holds the mutex.
  std::mutex mutex;
  Eigen::SparseMatrix<double> system;  // stiffness + M H, same pattern
  std::vector<Eigen::Index> diagonal;  // position of each diagonal entry in system's values
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::MetisOrdering<int>> solver;

  Impl(const PreparedMesh& m, std::shared_ptr<const RayScene> r, const HeatOptions& o)
      : mesh(m), options(o), threads(resolve_threads(o.threads)), rays(std::move(r)) {
    if (!rays) rays = std::make_shared<const RayScene>(m.positions, m.triangles);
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
    : HeatSolver(mesh, nullptr, options) {}

HeatSolver::HeatSolver(const PreparedMesh& mesh, std::shared_ptr<const RayScene> rays,
                       const HeatOptions& options)
    : impl_(std::make_unique<Impl>(mesh, std::move(rays), options)) {}

HeatSolver::~HeatSolver() = default;

namespace {

// Up to 4 bones tied for nearest per vertex; `count` of them are used.
struct NearestBones {
  std::array<int, 4> bone{};
  int count = 0;
  bool seen = false;  // false: no bone visible, bone[0] is the nearest one
};

// The nearest bone each vertex sees from inside the mesh (the bone whose surface is closest among
// the `max_tests` nearest); ties share the vertex.
std::vector<NearestBones> nearest_visible_bones(const Eigen::MatrixX3d& v,
                                                const std::vector<Sphere>& bones,
                                                const RayScene& rays, int max_tests,
                                                int threads) {
  constexpr int kGrain = 1024;
  const auto n = static_cast<int>(v.rows());
  const auto b = static_cast<int>(bones.size());
  const int tests = std::min(b, std::max(max_tests, 1));
  std::vector<NearestBones> out(static_cast<std::size_t>(n));
  parallel_chunks(n, kGrain, threads, [&](int, int begin, int end) {
    std::vector<double> gap(static_cast<std::size_t>(b));
    std::vector<int> order(static_cast<std::size_t>(b));
    const auto gaps_to = [&](const Eigen::Vector3d& p) {
      int closest = 0;
      for (int j = 0; j < b; ++j) {
        gap[j] = (bones[j].center - p).norm() - bones[j].radius;
        if (gap[j] < gap[closest]) closest = j;
      }
      return closest;
    };
    // Most vertices see their closest bone, alone: one ray and no sorting. Those rays go to
    // Embree as one stream; the other vertices take the sorted search below.
    std::vector<int> closest_of(static_cast<std::size_t>(end - begin));
    std::vector<int> segment_of(static_cast<std::size_t>(end - begin), -1);
    std::vector<char> alone(static_cast<std::size_t>(end - begin), 0);
    std::vector<RayScene::Segment> segments;
    segments.reserve(static_cast<std::size_t>(end - begin));
    for (int i = begin; i < end; ++i) {
      const Eigen::Vector3d p = v.row(i);
      const int closest = gaps_to(p);
      const int local = i - begin;
      closest_of[local] = closest;
      const double limit = gap[closest] + 1e-9;
      alone[local] = std::count_if(gap.begin(), gap.end(), [&](double g) { return g <= limit; }) == 1;
      const Eigen::Vector3d to = bones[closest].center - p;
      const double length = to.norm();
      if (alone[local] && length > 1e-9) {
        segment_of[local] = static_cast<int>(segments.size());
        segments.push_back({p, to / length, 1e-5, length * (1.0 - 1e-6)});
      }
    }
    std::vector<char> blocked(segments.size());
    rays.occluded(segments, blocked);

    const auto visible = [&](const Eigen::Vector3d& p, int j) {
      const Eigen::Vector3d to = bones[j].center - p;
      const double length = to.norm();
      return length <= 1e-9 || !rays.occluded(p, to / length, 1e-5, length * (1.0 - 1e-6));
    };
    for (int i = begin; i < end; ++i) {
      const int local = i - begin;
      NearestBones& near = out[i];
      if (alone[local] && (segment_of[local] < 0 || !blocked[segment_of[local]])) {
        near.bone[near.count++] = closest_of[local];
      } else {
        const Eigen::Vector3d p = v.row(i);
        gaps_to(p);
        std::iota(order.begin(), order.end(), 0);
        std::partial_sort(order.begin(), order.begin() + tests, order.end(), [&](int x, int y) {
          return gap[x] < gap[y] || (gap[x] == gap[y] && x < y);
        });
        double found_gap = 0.0;
        for (int k = 0; k < tests; ++k) {
          const int j = order[k];
          if (near.count > 0 && gap[j] > found_gap + 1e-9) break;
          if (!visible(p, j)) continue;
          if (near.count == 0) found_gap = gap[j];
          if (near.count < 4) near.bone[near.count++] = j;
        }
      }
      near.seen = near.count > 0;
      if (!near.seen) near.bone[near.count++] = closest_of[local];
    }
  });
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

HeatWeights HeatSolver::solve(const std::vector<Sphere>& bones, const Progress& progress) const {
  Impl& s = *impl_;
  const std::lock_guard lock(s.mutex);
  HeatWeights out;
  const Eigen::MatrixX3d& v = s.mesh.positions;
  const auto n = static_cast<int>(v.rows());
  const auto b = static_cast<int>(bones.size());
  if (b == 0) {
    out.error = "no bones to weight";
    return out;
  }
  if (!s.rays->ok()) {
    out.error = s.rays->error();
    return out;
  }

  auto start = std::chrono::steady_clock::now();
  const std::vector<NearestBones> nearest =
      nearest_visible_bones(v, bones, *s.rays, s.options.max_visibility_tests, s.threads);
  Eigen::VectorXd heat(n);
  for (int i = 0; i < n; ++i) {
    if (!nearest[i].seen) ++out.stats.unseen_vertices;
    const double d =
        std::max((bones[nearest[i].bone[0]].center - v.row(i).transpose()).norm(),
                 s.options.min_distance);
    heat(i) = 1.0 / (d * d);
  }
  if (out.stats.unseen_vertices > 0) {
    std::vector<char> part_seen(static_cast<std::size_t>(s.mesh.part_count), 0);
    for (int i = 0; i < n; ++i) {
      if (nearest[i].seen) part_seen[s.mesh.part_of[i]] = 1;
    }
    out.stats.unseen_parts =
        static_cast<int>(std::count(part_seen.begin(), part_seen.end(), char{0}));
  }
  out.times.nearest = seconds_since(start);
  if (progress && !progress(0.1)) {
    out.cancelled = true;
    return out;
  }

  // One factorization of L + M H serves every bone.
  start = std::chrono::steady_clock::now();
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
  out.times.factor = seconds_since(start);
  if (progress && !progress(0.3)) {
    out.cancelled = true;
    return out;
  }

  // Right-hand sides in blocks of columns: the factor is traversed once per block rather than
  // per bone, and the blocks are solved in parallel. A column's arithmetic does not depend on the
  // block it is in, so neither the block widths nor the thread count change any weight.
  start = std::chrono::steady_clock::now();
  out.weights.resize(n, b);
  const Eigen::SparseMatrix<double>& factor = s.solver.matrixL().nestedExpression();
  const auto& permutation = s.solver.permutationP();
  struct Block {
    int first, width;
  };
  std::vector<Block> blocks;
  for (int first = 0; first < b;) {
    const int left = b - first;
    const int width = left > 8 ? 16 : left > 4 ? 8 : 4;
    blocks.push_back({first, std::min(width, left)});
    first += width;
  }
  const auto solve_bones = [&](const Block& block, auto& x) {
    x.setZero();
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < nearest[i].count; ++k) {
        const int j = nearest[i].bone[k] - block.first;
        if (j >= 0 && j < block.width) x(permutation.indices()(i), j) = mh(i) / nearest[i].count;
      }
    }
    solve_block(factor, x);
    double lowest = 0.0;
    for (int i = 0; i < n; ++i) {
      const auto row = x.row(permutation.indices()(i));
      for (int j = 0; j < block.width; ++j) {
        out.weights(i, block.first + j) = static_cast<float>(row(j));
        lowest = std::min(lowest, row(j));
      }
    }
    return lowest;
  };
  // Each block's most negative value, combined in block order afterwards; blocks are run in
  // rounds of one per thread so progress can be reported (and a cancel seen) between rounds.
  std::vector<double> lowest(blocks.size(), 0.0);
  const int round = std::max(1, s.threads);
  std::vector<RowBlock<16>> wide(static_cast<std::size_t>(round));  // one per slot of a round
  for (int first = 0; first < static_cast<int>(blocks.size()); first += round) {
    const int count = std::min<int>(round, static_cast<int>(blocks.size()) - first);
    parallel_chunks(count, 1, s.threads, [&](int slot, int, int) {
      const int k = first + slot;
      const Block& block = blocks[k];
      if (block.width > 8) {
        RowBlock<16>& x = wide[slot];
        x.resize(n, 16);
        lowest[k] = solve_bones(block, x);
      } else if (block.width > 4) {
        RowBlock<8> x(n, 8);
        lowest[k] = solve_bones(block, x);
      } else {
        RowBlock<4> x(n, 4);
        lowest[k] = solve_bones(block, x);
      }
    });
    const int done = blocks[first + count - 1].first + blocks[first + count - 1].width;
    if (progress && !progress(0.3 + 0.7 * done / b)) {
      out.cancelled = true;
      return out;
    }
  }
  for (double l : lowest) out.stats.min_weight = std::min(out.stats.min_weight, l);

  // Clamp the small negative values cotangent weights allow on obtuse triangles, then make every
  // row a partition of unity again.
  constexpr int kGrain = 2048;
  std::vector<double> sum_error(static_cast<std::size_t>(chunk_count(n, kGrain)), 0.0);
  parallel_chunks(n, kGrain, s.threads, [&](int chunk, int begin, int end) {
    for (int i = begin; i < end; ++i) {
      double sum = 0.0;
      double clamped = 0.0;
      for (int j = 0; j < b; ++j) {
        const double x = out.weights(i, j);
        sum += x;
        clamped += std::max(x, 0.0);
      }
      sum_error[chunk] = std::max(sum_error[chunk], std::abs(sum - 1.0));
      if (!(clamped > 0.0)) {  // cannot happen for an SPD solve, but never divide by zero
        out.weights.row(i).setZero();
        out.weights(i, nearest[i].bone[0]) = 1.0f;
        continue;
      }
      for (int j = 0; j < b; ++j) {
        out.weights(i, j) = static_cast<float>(std::max<double>(out.weights(i, j), 0.0) / clamped);
      }
    }
  });
  for (double e : sum_error) out.stats.max_sum_error = std::max(out.stats.max_sum_error, e);
  out.times.solve = seconds_since(start);
  return out;
}

}  // namespace posable::rigging
