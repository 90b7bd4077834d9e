#include <rigging/heat_weights.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <thread>
#include <type_traits>

#include <Eigen/Geometry>
#include <iostream>  // Eigen's METIS support reports through std::cerr

#include <Eigen/MetisSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "bone_spacing.h"
#include "edge_adjacency.h"
#include "huge_pages.h"
#include "nearest_bones.h"
#include "parallel.h"
#include "ray_scene.h"

namespace posable::rigging {
namespace {

// Cotangent stiffness matrix: positive semi-definite, rows sum to zero. Assembled straight into
// compressed columns (the vertex and its neighbours along `edges`, sorted): each entry adds up
// its terms in the order a list of triplets by triangle and corner would, from -0 (which leaves
// any first term as it is), so the matrix is bit for bit the one Eigen's setFromTriplets makes of
// that list, without the list (twelve triplets per triangle) or its sorting.
Eigen::SparseMatrix<double> cotangent_stiffness(const Eigen::MatrixX3d& v,
                                                const Eigen::MatrixX3i& f,
                                                const std::vector<std::array<int, 2>>& edges) {
  const auto n = static_cast<int>(v.rows());
  // Column c holds its lower neighbours, c, then its higher ones, each run ascending: the edges
  // come sorted, so a sweep over them fills every run in order.
  std::vector<int> lower(static_cast<std::size_t>(n), 0);
  std::vector<int> outer(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 0; i < n; ++i) ++outer[i + 1];  // the diagonal
  for (const auto& [a, b] : edges) {
    ++outer[a + 1];
    ++outer[b + 1];
    ++lower[b];
  }
  for (int i = 0; i < n; ++i) outer[i + 1] += outer[i];
  Eigen::SparseMatrix<double> stiffness(n, n);
  stiffness.resizeNonZeros(outer[n]);
  std::copy(outer.begin(), outer.end(), stiffness.outerIndexPtr());
  int* inner = stiffness.innerIndexPtr();
  std::vector<int> diagonal(static_cast<std::size_t>(n));
  {
    std::vector<int> low(outer.begin(), outer.end() - 1);
    std::vector<int> high(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      diagonal[i] = outer[i] + lower[i];
      inner[diagonal[i]] = i;
      high[i] = diagonal[i] + 1;
    }
    for (const auto& [a, b] : edges) {
      inner[high[a]++] = b;
      inner[low[b]++] = a;
    }
  }
  double* value = stiffness.valuePtr();
  std::fill(value, value + outer[n], -0.0);
  // A column holds a vertex and its few neighbours: a scan finds a row sooner than a search.
  const auto at = [&](int row, int col) -> double& {
    int p = outer[col];
    while (inner[p] != row) ++p;
    return value[p];
  };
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
      at(i, j) += -w;
      at(j, i) += -w;
      value[diagonal[i]] += w;
      value[diagonal[j]] += w;
    }
  }
  for (int i = 0; i < n; ++i) value[diagonal[i]] += 0.0;
  return stiffness;
}

#if defined(__GNUC__)
#define POSABLE_INLINE inline __attribute__((always_inline))
#else
#define POSABLE_INLINE inline
#endif

// A block of right-hand sides stored row by row (one row per vertex).
template <int Width>
using RowBlock = Eigen::Matrix<double, Eigen::Dynamic, Width, Eigen::RowMajor>;

// Whether every value of a row is +0 or -0 (as Eigen's isZero(0); NaN is not): all their bits
// but the sign are 0. An OR of the bits vectorizes where comparisons would not.
template <int Width>
POSABLE_INLINE bool row_is_zero(const double* row) {
  std::uint64_t bits = 0;
  for (int c = 0; c < Width; ++c) {
    std::uint64_t u;
    std::memcpy(&u, row + c, sizeof(u));
    bits |= u;
  }
  return (bits & ~(std::uint64_t{1} << 63)) == 0;
}

// Solves L Lᵀ x = b for a block of right-hand sides, so that each entry of the factor is read
// once per block and applied to all columns at once. `x` holds the permuted right-hand sides on
// entry and the permuted solutions on return. Every operation is lane by lane, in the order of
// the scalar code (a multiplication, then a subtraction, each rounded: the build never fuses
// them), so vectors of any width give the very same values. A row is handled as packs of
// `Lanes` doubles in the compiler's vector types; the row being finished stays in registers.
//
// On x86-64 the code is compiled for SSE2 (packs of 2), AVX (4) and AVX-512 (8), and the widest
// the processor has is chosen at run time: only the speed differs.

template <int Lanes>
struct Pack;
template <>
struct Pack<2> {
  typedef double type __attribute__((vector_size(16), aligned(8)));
};
template <>
struct Pack<4> {
  typedef double type __attribute__((vector_size(32), aligned(8)));
};
template <>
struct Pack<8> {
  typedef double type __attribute__((vector_size(64), aligned(8)));
};

template <int Width, int Lanes>
POSABLE_INLINE void solve_block_packs(const Eigen::SparseMatrix<double>& factor, double* rows) {
  using P = typename Pack<(Width < Lanes ? Width : Lanes)>::type;
  constexpr int lanes = Width < Lanes ? Width : Lanes;
  constexpr int packs = Width / lanes;
  static_assert(packs * lanes == Width);
  const auto n = static_cast<int>(factor.cols());
  const int* outer = factor.outerIndexPtr();
  const int* inner = factor.innerIndexPtr();
  const double* value = factor.valuePtr();
  // Unaligned loads and stores, by reference (a vector returned by value would be passed in
  // another way than code for narrower vectors expects).
  const auto load = [](P& p, const double* from) { __builtin_memcpy(&p, from, sizeof(P)); };
  const auto store = [](double* to, const P& p) { __builtin_memcpy(to, &p, sizeof(P)); };
  for (int j = 0; j < n; ++j) {  // L y = b, column by column
    // A block's bones heat only their own vertices, so most of y stays zero until the columns
    // near the root: a zero row changes nothing below it (every value is +0, never -0, and
    // finite, so x - v * 0 is x), and skipping it gives the very same y.
    double* xj = rows + static_cast<std::ptrdiff_t>(j) * Width;
    if (row_is_zero<Width>(xj)) continue;
    const int first = outer[j];
    const double diagonal = value[first];  // the diagonal comes first in each column
    P r[packs];
    for (int k = 0; k < packs; ++k) {
      load(r[k], xj + k * lanes);
      r[k] = r[k] / diagonal;
      store(xj + k * lanes, r[k]);
    }
    for (int p = first + 1; p < outer[j + 1]; ++p) {
      double* xi = rows + static_cast<std::ptrdiff_t>(inner[p]) * Width;
      const double v = value[p];
      for (int k = 0; k < packs; ++k) {
        P y;
        load(y, xi + k * lanes);
        const P product = v * r[k];
        y = y - product;
        store(xi + k * lanes, y);
      }
    }
  }
  for (int j = n - 1; j >= 0; --j) {  // Lᵀ x = y
    const int first = outer[j];
    double* xj = rows + static_cast<std::ptrdiff_t>(j) * Width;
    P r[packs];
    for (int k = 0; k < packs; ++k) load(r[k], xj + k * lanes);
    for (int p = first + 1; p < outer[j + 1]; ++p) {
      const double* xi = rows + static_cast<std::ptrdiff_t>(inner[p]) * Width;
      const double v = value[p];
      for (int k = 0; k < packs; ++k) {
        P y;
        load(y, xi + k * lanes);
        const P product = v * y;
        r[k] = r[k] - product;
      }
    }
    const double diagonal = value[first];
    for (int k = 0; k < packs; ++k) {
      r[k] = r[k] / diagonal;
      store(xj + k * lanes, r[k]);
    }
  }
}

// Under AddressSanitizer only the 2-lane build: the wide ones keep packs of 32 and 64 bytes on
// the stack at its low optimization, which GCC moves with aligned instructions, and the frames
// it gives for use after return are not aligned so. The code is the same template for every
// width.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define POSABLE_SOLVE_X86 1
template <int Width>
__attribute__((target("avx"))) void solve_block_avx(const Eigen::SparseMatrix<double>& factor,
                                                    double* rows) {
  solve_block_packs<Width, 4>(factor, rows);
}
template <int Width>
__attribute__((target("avx512f"))) void solve_block_avx512(
    const Eigen::SparseMatrix<double>& factor, double* rows) {
  solve_block_packs<Width, 8>(factor, rows);
}
#endif

// The widest vectors, of at most `lanes` doubles (0: any), the processor has.
int vector_lanes(int lanes) {
  if (lanes <= 0) lanes = 8;
#ifdef POSABLE_SOLVE_X86
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  static const bool avx = __builtin_cpu_supports("avx");
  if (lanes >= 8 && avx512) return 8;
  if (lanes >= 4 && avx) return 4;
#endif
  return 2;
}

template <int Width>
void solve_block(const Eigen::SparseMatrix<double>& factor, RowBlock<Width>& x, int lanes) {
#ifdef POSABLE_SOLVE_X86
  if (lanes == 8) {
    solve_block_avx512<Width>(factor, x.data());
    return;
  }
  if (lanes == 4) {
    solve_block_avx<Width>(factor, x.data());
    return;
  }
#endif
  static_cast<void>(lanes);
  solve_block_packs<Width, 2>(factor, x.data());
}

// Clamps the negative weights of rows [begin, end) of `weights` (`b` floats a row) to zero and
// scales each row to sum to one (a row with nothing positive goes wholly to its first bone);
// returns the largest |sum - 1| before. On entry a row holds bone j's weight at `position[j]`,
// on return at j. A row's sums go in bone order, each addition waiting on the last: four rows
// are summed side by side, each in its own order, so that the waits overlap. Each weight is
// clamped and divided as scalar code does it, so that any way of doing it gives the same floats.
// `scratch` holds 4 rows. This is the way for 2-lane vectors; normalise_rows_across() is faster
// with wider ones.
POSABLE_INLINE double normalise_rows_by_row(float* weights, int b, int begin, int end,
                                            const int* first_bone, const int* position,
                                            float* scratch) {
  constexpr int side = 4;
  double error = 0.0;
  for (int i = begin; i < end; i += side) {
    const int rows = std::min(side, end - i);
    for (int r = 0; r < rows; ++r) {
      const float* from = weights + static_cast<std::ptrdiff_t>(i + r) * b;
      float* to = scratch + static_cast<std::ptrdiff_t>(r) * b;
      for (int j = 0; j < b; ++j) to[j] = from[position[j]];
    }
    std::array<const float*, side> row{};
    for (int r = 0; r < side; ++r) {
      row[r] = scratch + static_cast<std::ptrdiff_t>(std::min(r, rows - 1)) * b;
    }
    std::array<double, side> sum{};
    std::array<double, side> clamped{};
    for (int j = 0; j < b; ++j) {
      for (int r = 0; r < side; ++r) {
        const double x = row[r][j];
        sum[r] += x;
        clamped[r] += std::max(x, 0.0);
      }
    }
    for (int r = 0; r < rows; ++r) {
      error = std::max(error, std::abs(sum[r] - 1.0));
      float* w = weights + static_cast<std::ptrdiff_t>(i + r) * b;
      if (!(clamped[r] > 0.0)) {  // cannot happen for an SPD solve, but never divide by zero
        std::fill(w, w + b, 0.0f);
        w[first_bone[i + r]] = 1.0f;
        continue;
      }
      const double c = clamped[r];
      const float* x = row[r];
      for (int j = 0; j < b; ++j) {
        const double y = x[j] < 0.0f ? 0.0 : static_cast<double>(x[j]);  // std::max(x, 0.0)
        w[j] = static_cast<float>(y / c);
      }
    }
  }
  return error;
}

#ifdef POSABLE_SOLVE_X86
// normalise_rows_by_row() with four rows taken side by side, a vector lane each (`scratch` holds
// them interleaved, 4 floats per bone), so that the waits overlap and every step is one vector
// operation: the sums, the clamp and the division of each weight, each lane rounded as the scalar
// code rounds it, so that the floats are the same whatever the vectors' width.
POSABLE_INLINE double normalise_rows_across(float* weights, int b, int begin, int end,
                                            const int* first_bone, const int* position,
                                            float* scratch) {
  constexpr int side = 4;
  typedef double D4 __attribute__((vector_size(32), aligned(8)));
  typedef float F4 __attribute__((vector_size(16), aligned(4)));
  typedef std::int64_t I4 __attribute__((vector_size(32), aligned(8)));
  double error = 0.0;
  for (int i = begin; i < end; i += side) {
    const int rows = std::min(side, end - i);
    for (int r = 0; r < side; ++r) {  // missing rows repeat the last
      const float* from = weights + static_cast<std::ptrdiff_t>(i + std::min(r, rows - 1)) * b;
      for (int j = 0; j < b; ++j) scratch[side * j + r] = from[position[j]];
    }
    const D4 zero = {0.0, 0.0, 0.0, 0.0};
    // Vectors go by reference (one returned by value would be passed in another way than code
    // for narrower vectors expects). x at bone j, and clamped as std::max(x, 0.0) is: negative
    // values to +0, NaN and -0 as they are.
    const auto load = [&](int j, D4& x, D4& y) {
      F4 f;
      __builtin_memcpy(&f, scratch + side * j, sizeof(f));
      x = __builtin_convertvector(f, D4);
      const I4 negative = x < zero;
      I4 bits;
      __builtin_memcpy(&bits, &x, sizeof(bits));
      bits &= ~negative;
      __builtin_memcpy(&y, &bits, sizeof(y));
    };
    D4 sum = zero;
    D4 clamped = zero;
    for (int j = 0; j < b; ++j) {
      D4 x, y;
      load(j, x, y);
      sum = sum + x;
      clamped = clamped + y;
    }
    for (int j = 0; j < b; ++j) {
      D4 x, y;
      load(j, x, y);
      const F4 w = __builtin_convertvector(y / clamped, F4);
      for (int r = 0; r < rows; ++r) weights[static_cast<std::ptrdiff_t>(i + r) * b + j] = w[r];
    }
    for (int r = 0; r < rows; ++r) {
      error = std::max(error, std::abs(sum[r] - 1.0));
      if (!(clamped[r] > 0.0)) {  // cannot happen for an SPD solve, but never divide by zero
        float* w = weights + static_cast<std::ptrdiff_t>(i + r) * b;
        std::fill(w, w + b, 0.0f);
        w[first_bone[i + r]] = 1.0f;
      }
    }
  }
  return error;
}

__attribute__((target("avx"))) double normalise_rows_avx(float* weights, int b, int begin, int end,
                                                         const int* first_bone, const int* position,
                                                         float* scratch) {
  return normalise_rows_across(weights, b, begin, end, first_bone, position, scratch);
}
__attribute__((target("avx512f"))) double normalise_rows_avx512(float* weights, int b, int begin,
                                                                int end, const int* first_bone,
                                                                const int* position,
                                                                float* scratch) {
  return normalise_rows_across(weights, b, begin, end, first_bone, position, scratch);
}
#endif

double normalise_rows(float* weights, int b, int begin, int end, const int* first_bone,
                      const int* position, float* scratch, int lanes) {
#ifdef POSABLE_SOLVE_X86
  if (lanes == 8) {
    return normalise_rows_avx512(weights, b, begin, end, first_bone, position, scratch);
  }
  if (lanes == 4) return normalise_rows_avx(weights, b, begin, end, first_bone, position, scratch);
#endif
  static_cast<void>(lanes);
  return normalise_rows_by_row(weights, b, begin, end, first_bone, position, scratch);
}

// What the last solve's rays from each vertex to its closest bone found: a slider step keeps most
// spheres as they were, and a ray to the same centre from the same vertex meets the same faces.
struct RayCache {
  std::vector<Eigen::Vector3d> centre;  // per vertex; NaN where no ray has been cast
  std::vector<char> blocked;
};

using Metis = Eigen::MetisOrdering<int>;
using SimplicialLLT = Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Metis>;
using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

// The inverse of the fill-reducing permutation Eigen's MetisOrdering finds for the stiffness
// matrix of a mesh with these `edges` (each once, ascending as prepare_mesh lists them): its graph
// is the matrix's pattern without the diagonal, each vertex's neighbours ascending as the
// matrix's columns hold them, so the edges alone give METIS the same graph before any value is
// known. Empty where METIS fails, as Eigen's is.
Permutation metis_inverse_permutation(const std::vector<std::array<int, 2>>& edges, int n) {
  EdgeAdjacency<idx_t> graph = edge_adjacency<idx_t>(edges, n);
  idx_t count = n;
  std::vector<idx_t> perm(static_cast<std::size_t>(n));
  std::vector<idx_t> iperm(static_cast<std::size_t>(n));
  Permutation pinv;
  if (METIS_NodeND(&count, graph.first.data(), graph.neighbour.data(), nullptr, nullptr,
                   perm.data(), iperm.data()) != METIS_OK) {
    return pinv;
  }
  pinv.resize(n);
  for (int j = 0; j < n; ++j) pinv.indices()(iperm[j]) = j;
  return pinv;
}

// What every factorization of one pattern shares (the symbolic part of the up-looking
// algorithm Eigen's simplicial LLT uses). Row k of L has an entry L(k, i) for each i on the
// paths up the elimination tree from the entries of the matrix's column k, each path stopping
// below the nodes an earlier one took; the algorithm computes the last path first, each from
// its lowest node up. So a row is kept as its paths in that order, each as its lowest node and
// length (a few per row, where the row's entries are many), and the factorization follows the
// parents without the walks' marks. For each column of L, where the run of consecutive rows
// that ends it begins.
struct FactorShape {
  std::vector<int> row_start;    // row k's paths are [row_start[k], row_start[k + 1])
  std::vector<int> path_from;    // per path: its lowest node
  std::vector<int> path_length;  // per path: its nodes
  std::vector<int> run_from;     // per column: the index of the first row of its last run
};

// One factorization's rows: the upper triangle of the permuted matrix, the factor being
// computed (its pattern in place), which rows to compute, and per column of the factor how many
// of its values are in place (1 for each column at the start). Where rows are kept (`again`),
// those counts are moved on past the kept rows' values, which come first in a column's
// ascending rows, as rows come in ascending order.
struct FactorRows {
  const Eigen::SparseMatrix<double>& a;
  Eigen::SparseMatrix<double>& l;
  const FactorShape& shape;
  const int* parent;  // in the elimination tree
  const char* redo;
  bool again;
  int* filled;
  double shift_scale;
  double shift_offset;
};

// Rows `order` of L that `f.redo` marks, each as Eigen's factorize_preordered computes it (LLT,
// no shift), operation for operation; false where a pivot is not positive. `y` is n zeros, and
// is again on return. Near the root the factor is all but dense, so a column's rows mostly end
// in one long run: its updates to those rows go over consecutive values, in vectors of `Lanes`
// doubles, each lane as the scalar code (every y is the same; each update is to its own row, so
// their order does not matter).
template <int Lanes>
POSABLE_INLINE bool factor_rows_packs(const FactorRows& f, const std::vector<int>& order,
                                      double* y) {
  using P = typename Pack<Lanes>::type;
  const int* ao = f.a.outerIndexPtr();
  const int* ai = f.a.innerIndexPtr();
  const double* ax = f.a.valuePtr();
  const int* lp = f.l.outerIndexPtr();
  const int* li = f.l.innerIndexPtr();
  double* lx = f.l.valuePtr();
  const int* start = f.shape.row_start.data();
  const int* path_from = f.shape.path_from.data();
  const int* path_length = f.shape.path_length.data();
  const int* run_from = f.shape.run_from.data();
  for (const int k : order) {
    if (!f.redo[k]) continue;
    for (int p = ao[k]; p < ao[k + 1]; ++p) {
      if (ai[p] <= k) y[ai[p]] += ax[p];
    }
    double d = y[k] * f.shift_scale + f.shift_offset;
    y[k] = 0.0;
    for (int e = start[k]; e < start[k + 1]; ++e) {
      for (int i = path_from[e], left = path_length[e]; left > 0; --left, i = f.parent[i]) {
        if (f.again) {
          while (li[lp[i] + f.filled[i]] < k) ++f.filled[i];
        }
        const int at = lp[i] + f.filled[i]++;
        double yi = y[i];
        y[i] = 0.0;
        const double l_ki = yi = yi / lx[lp[i]];
        int p = lp[i] + 1;
        for (const int run = std::clamp(run_from[i], p, at); p < run; ++p) {
          y[li[p]] -= lx[p] * yi;
        }
        double* to = y + li[p];  // the rows of the run, consecutive
        const double* from = lx + p;
        const int count = at - p;
        int q = 0;
        for (; q + Lanes <= count; q += Lanes) {
          P t;
          P v;
          __builtin_memcpy(&t, to + q, sizeof(P));
          __builtin_memcpy(&v, from + q, sizeof(P));
          const P product = v * yi;
          t = t - product;
          __builtin_memcpy(to + q, &t, sizeof(P));
        }
        for (; q < count; ++q) to[q] -= from[q] * yi;
        d -= l_ki * yi;
        lx[at] = l_ki;
      }
    }
    if (d <= 0.0) return false;
    lx[lp[k]] = std::sqrt(d);
  }
  return true;
}

#ifdef POSABLE_SOLVE_X86
__attribute__((target("avx"))) bool factor_rows_avx(const FactorRows& f,
                                                    const std::vector<int>& order, double* y) {
  return factor_rows_packs<4>(f, order, y);
}
__attribute__((target("avx512f"))) bool factor_rows_avx512(const FactorRows& f,
                                                           const std::vector<int>& order,
                                                           double* y) {
  return factor_rows_packs<8>(f, order, y);
}
#endif

bool factor_rows(const FactorRows& f, const std::vector<int>& order, double* y, int lanes) {
#ifdef POSABLE_SOLVE_X86
  if (lanes == 8) return factor_rows_avx512(f, order, y);
  if (lanes == 4) return factor_rows_avx(f, order, y);
#endif
  static_cast<void>(lanes);
  return factor_rows_packs<2>(f, order, y);
}

// Subtrees of a forest to do side by side on `threads` threads, and the nodes above them
// (`top`, which wait for them). The forest is `nodes` (ascending, each parent after its
// children, as in an elimination tree) with `parent` (-1 or a node of `nodes`), and `work` each
// node's own. The heaviest subtree is taken apart (its root joins the top), again and again:
// until every piece is small next to a thread's share, or the top holds too much of the work to
// be worth it; or, `quickest`, as far as it goes, keeping the split where the top's work and the
// most that a thread is given of the pieces (each, heaviest first, to the thread with least, as
// parallel_chunks() hands them out) is least. Each subtree's nodes and the top in ascending
// order, the heaviest subtree first; none where that leaves fewer than two.
struct ForestSplit {
  std::vector<std::vector<int>> subtrees;
  std::vector<int> top;
};

ForestSplit split_forest(const std::vector<int>& nodes, const int* parent,
                         const std::vector<double>& work, int threads, bool quickest) {
  std::vector<double> total_of(work.size(), 0.0);  // a node's subtree
  std::vector<std::vector<int>> children(work.size());
  std::vector<int> roots;
  double total = 0.0;
  for (const int k : nodes) {
    total_of[k] += work[k];
    if (parent[k] >= 0) {
      total_of[parent[k]] += total_of[k];
      children[parent[k]].push_back(k);
    } else {
      roots.push_back(k);
      total += total_of[k];
    }
  }
  const auto heavier = [&](int a, int b) {
    return total_of[a] < total_of[b] || (total_of[a] == total_of[b] && a < b);
  };
  const auto most_given = [&](const std::vector<int>& pieces) {
    std::vector<int> order(pieces);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return heavier(b, a); });
    std::vector<double> load(static_cast<std::size_t>(threads), 0.0);
    for (const int k : order) *std::min_element(load.begin(), load.end()) += total_of[k];
    return *std::max_element(load.begin(), load.end());
  };
  const double small = total / ((quickest ? 8.0 : 4.0) * threads);
  std::vector<int> pieces = roots;
  std::vector<int> taken;  // the roots taken apart, in turn
  double top_work = 0.0;
  double best = most_given(pieces);
  std::size_t best_taken = 0;
  std::make_heap(pieces.begin(), pieces.end(), heavier);
  while (!pieces.empty() && total_of[pieces.front()] > small &&
         (quickest || top_work < 0.3 * total)) {
    std::pop_heap(pieces.begin(), pieces.end(), heavier);
    const int k = pieces.back();
    pieces.pop_back();
    for (int c : children[k]) {
      pieces.push_back(c);
      std::push_heap(pieces.begin(), pieces.end(), heavier);
    }
    taken.push_back(k);
    top_work += work[k];
    if (quickest) {
      const double t = top_work + most_given(pieces);
      if (t < best) {
        best = t;
        best_taken = taken.size();
      }
    }
  }
  if (quickest) {  // back to the best split
    taken.resize(best_taken);
    pieces = roots;
    for (const int k : taken) {
      pieces.erase(std::find(pieces.begin(), pieces.end(), k));
      pieces.insert(pieces.end(), children[k].begin(), children[k].end());
    }
  }
  if (pieces.size() < 2) return {};
  ForestSplit split;
  split.top = std::move(taken);
  std::sort(split.top.begin(), split.top.end());
  std::sort(pieces.begin(), pieces.end(), [&](int a, int b) { return heavier(b, a); });
  for (int root : pieces) {
    std::vector<int> subtree;
    std::vector<int> stack = {root};
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      subtree.push_back(k);
      stack.insert(stack.end(), children[k].begin(), children[k].end());
    }
    std::sort(subtree.begin(), subtree.end());
    split.subtrees.push_back(std::move(subtree));
  }
  return split;
}

// Eigen's simplicial LLT with its numeric factorization spread over threads. Row k of L (the
// up-looking algorithm Eigen uses) reads and extends only the columns of k's subtree in the
// elimination tree, so disjoint subtrees are factored side by side, and the nodes above them
// after (those again in subtrees side by side, then the rest in order). Each row is computed
// exactly as Eigen computes it, operation for operation, so the factor is the same, bit for bit,
// for any thread count.
class ParallelLLT : public SimplicialLLT {
 public:
  // analyzePattern(a) with the ordering given (`pinv`, as metis_inverse_permutation() gives it)
  // rather than computed from `a`; then keeps P a Pᵀ (the upper triangle Eigen's factorize()
  // permutes `a` into, in the order Eigen lays it out) and where each vertex's diagonal entry
  // lies in it, so that a factorization of a + diag(d) needs neither `a` nor a permutation of its
  // own.
  void analyze(const Eigen::SparseMatrix<double>& a, const Permutation& pinv) {
    m_Pinv = pinv;
    if (m_Pinv.size() > 0) {
      m_P = m_Pinv.inverse();
    } else {
      m_P.resize(0);
    }
    keep_permuted(a);
    analyzePattern_preordered(permuted_, false);
    // L's values and row indices are first written by keep_shape() and the first factorize().
    prefer_huge_pages(m_matrix.valuePtr(), sizeof(double) * m_matrix.nonZeros());
    prefer_huge_pages(m_matrix.innerIndexPtr(), sizeof(int) * m_matrix.nonZeros());
  }

  // Splits the elimination tree for `threads`, with the row work keep_shape() gives: subtrees_
  // to factor side by side, then the nodes above them, top_, which are split again:
  // top_subtrees_ side by side, then top_rest_ (the solves split only once). Below the top a
  // node's work is taken as its column count squared; in it, where the factor is all but dense
  // and a few long rows hold most of the work, as the updates that compute its row.
  void plan(int threads, const std::vector<double>& row_work) {
    const auto n = static_cast<int>(m_parent.size());
    const int* lp = m_matrix.outerIndexPtr();
    subtrees_.clear();
    top_.clear();
    is_top_.clear();
    top_subtrees_.clear();
    top_rest_.clear();
    if (threads <= 1 || n < 2048) return;
    std::vector<double> work(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      const double count = lp[k + 1] - lp[k];
      work[k] = count * count;
    }
    std::vector<int> all(static_cast<std::size_t>(n));
    std::iota(all.begin(), all.end(), 0);
    ForestSplit below = split_forest(all, m_parent.data(), work, threads, false);
    if (below.subtrees.empty()) return;
    subtrees_ = std::move(below.subtrees);
    top_ = std::move(below.top);
    is_top_.assign(static_cast<std::size_t>(n), 0);
    for (const int k : top_) is_top_[k] = 1;
    ForestSplit above = split_forest(top_, m_parent.data(), row_work, threads, true);
    top_subtrees_ = std::move(above.subtrees);
    top_rest_ = top_subtrees_.empty() ? top_ : std::move(above.top);
  }

  // P a Pᵀ into permuted_, its values into base_ and each vertex's diagonal entry into
  // diagonal_, for analyze().
  void keep_permuted(const Eigen::SparseMatrix<double>& a) {
    // Permuting entry numbers instead of values gives, for each entry of the permuted matrix,
    // the entry of `a` it copies.
    // Assigned rather than copy-constructed: Eigen's copy constructor leaks its first array when
    // a later allocation fails, and the out-of-memory test makes every allocation fail in turn.
    Eigen::SparseMatrix<double> numbers;
    numbers = a;
    for (Eigen::Index k = 0; k < numbers.nonZeros(); ++k) {
      numbers.valuePtr()[k] = static_cast<double>(k);
    }
    Eigen::internal::permute_symm_to_symm<Eigen::Lower, Eigen::Upper>(numbers, permuted_,
                                                                      m_P.indices().data());
    std::vector<int> vertex_of(static_cast<std::size_t>(a.nonZeros()), -1);
    for (Eigen::Index c = 0; c < a.outerSize(); ++c) {
      for (Eigen::Index p = a.outerIndexPtr()[c]; p < a.outerIndexPtr()[c + 1]; ++p) {
        if (a.innerIndexPtr()[p] == c) vertex_of[p] = static_cast<int>(c);
      }
    }
    base_.resize(static_cast<std::size_t>(permuted_.nonZeros()));
    diagonal_.assign(static_cast<std::size_t>(a.cols()), 0);
    for (Eigen::Index k = 0; k < permuted_.nonZeros(); ++k) {
      const auto from = static_cast<int>(permuted_.valuePtr()[k]);
      base_[k] = a.valuePtr()[from];
      if (vertex_of[from] >= 0) diagonal_[vertex_of[from]] = k;
    }
  }

  // After analyze(): the factor's shape (see FactorShape), and its row indices, which are
  // the same for every factorization and so are written once here. Returns each row's work for
  // plan(): 1 + the updates of y that compute it.
  std::vector<double> keep_shape() {
    const Eigen::SparseMatrix<double>& ap = permuted_;
    const auto n = static_cast<int>(ap.cols());
    const int* lp = m_matrix.outerIndexPtr();
    int* li = m_matrix.innerIndexPtr();
    FactorShape& shape = shape_;
    shape.row_start.assign(static_cast<std::size_t>(n) + 1, 0);
    shape.path_from.clear();
    shape.path_length.clear();
    std::vector<int> tags(static_cast<std::size_t>(n), -1);
    std::vector<int> filled(static_cast<std::size_t>(n), 0);
    std::vector<double> row_work(static_cast<std::size_t>(n), 1.0);
    std::vector<std::array<int, 2>> paths;  // of one row, in the matrix's order
    for (int k = 0; k < n; ++k) {
      tags[k] = k;
      paths.clear();
      for (Eigen::SparseMatrix<double>::InnerIterator it(ap, k); it; ++it) {
        int i = static_cast<int>(it.index());
        if (i > k) continue;
        const int from = i;
        int length = 0;
        for (; tags[i] != k; i = m_parent[i]) {
          tags[i] = k;
          ++length;
        }
        if (length > 0) paths.push_back({from, length});
      }
      for (auto path = paths.rbegin(); path != paths.rend(); ++path) {
        shape.path_from.push_back((*path)[0]);
        shape.path_length.push_back((*path)[1]);
        int i = (*path)[0];
        for (int left = (*path)[1]; left > 0; --left, i = m_parent[i]) {
          li[lp[i] + ++filled[i]] = k;  // after the diagonal and the rows above k
          row_work[k] += filled[i];
        }
      }
      li[lp[k]] = k;
      shape.row_start[k + 1] = static_cast<int>(shape.path_from.size());
    }
    shape.run_from.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      int q = lp[i + 1] - 1;
      while (q > lp[i] + 1 && li[q - 1] == li[q] - 1) --q;
      shape.run_from[i] = std::max(q, lp[i] + 1);
    }
    return row_work;
  }

  // factorize() of a + diag(d), for the `a` given to analyze(), on up to `threads`
  // threads. The sums are those of adding d to a copy of a's values, so the factor is the same.
  //
  // Row k of L depends only on the rows and columns of a + diag(d) in k's subtree of the
  // elimination tree. So where the last factorization succeeded, only the rows above a vertex
  // whose d changed are computed again, and the rest are kept: the factor is still the one a
  // whole factorization makes, bit for bit. Moving a slider by one handle changes the heat near
  // one bone, which leaves about half of the work (most of it, for small changes) undone.
  void factorize_parallel(const Eigen::VectorXd& d, int threads, int lanes) {
    const auto n = static_cast<int>(d.size());
    Eigen::SparseMatrix<double>& ap = permuted_;
    std::copy(base_.begin(), base_.end(), ap.valuePtr());
    for (int i = 0; i < n; ++i) ap.valuePtr()[diagonal_[i]] += d(i);
    m_diag.resize(0);
    // The rows to compute: all, or the changed vertices and their ancestors.
    std::vector<char> redo(static_cast<std::size_t>(n), 1);
    const bool again = factored_d_.size() == static_cast<std::size_t>(n);
    if (again) {
      std::fill(redo.begin(), redo.end(), char{0});
      for (int i = 0; i < n; ++i) {
        if (factored_d_[i] == d(i)) continue;
        for (int k = m_P.indices()(i); k >= 0 && !redo[k]; k = m_parent[k]) redo[k] = 1;
      }
    }
    factored_d_.clear();  // until this factorization has succeeded
    m_nonZerosPerCol.setOnes();
    const FactorRows to_do{ap,
                           m_matrix,
                           shape_,
                           m_parent.data(),
                           redo.data(),
                           again,
                           m_nonZerosPerCol.data(),
                           m_shiftScale,
                           m_shiftOffset};
    std::atomic<bool> ok{true};
    const auto rows = [&](const std::vector<int>& order) {
      std::vector<double> y(static_cast<std::size_t>(n), 0.0);
      if (!factor_rows(to_do, order, y.data(), lanes)) ok = false;
    };
    if (subtrees_.empty() || threads <= 1) {
      std::vector<int> all(static_cast<std::size_t>(n));
      std::iota(all.begin(), all.end(), 0);
      rows(all);
    } else {
      parallel_chunks(static_cast<int>(subtrees_.size()), 1, threads,
                      [&](int, int begin, int) { rows(subtrees_[begin]); });
      if (ok) {
        parallel_chunks(static_cast<int>(top_subtrees_.size()), 1, threads,
                        [&](int, int begin, int) { rows(top_subtrees_[begin]); });
      }
      if (ok) rows(top_rest_);
    }
    m_info = ok ? Eigen::Success : Eigen::NumericalIssue;
    m_factorizationIsOk = true;
    if (ok) factored_d_.assign(d.data(), d.data() + n);
  }

  // solve_block's L Lᵀ x = b, with x as there, on up to `threads` threads over the subtrees of
  // the plan (one workspace for all threads, where a block per thread needs one each). The
  // nonzeros of column j of L are ancestors of j in the elimination tree, in ascending order:
  // first those in j's subtree of the plan, then those above it. So the forward solve does each
  // subtree on its own up to the rows above, then goes through all columns in order applying
  // what each gives the rows above; the backward solve does the rows above first, then each
  // subtree. Every row goes through the operations of solve_block, in its order: the same x.
  template <class Rows>
  void solve_parallel(Rows& x, int threads, std::vector<int>& above_from) const {
    const auto n = static_cast<int>(m_matrix.cols());
    const int* outer = m_matrix.outerIndexPtr();
    const int* inner = m_matrix.innerIndexPtr();
    const double* value = m_matrix.valuePtr();
    above_from.resize(static_cast<std::size_t>(n));
    const auto subtree_count = static_cast<int>(subtrees_.size());
    parallel_chunks(subtree_count, 1, threads, [&](int, int at, int) {
      for (const int j : subtrees_[at]) {
        if (x.row(j).isZero(0.0)) continue;
        const int first = outer[j];
        x.row(j) /= value[first];
        int p = first + 1;
        for (; p < outer[j + 1] && !is_top_[inner[p]]; ++p) {
          x.row(inner[p]) -= value[p] * x.row(j);
        }
        above_from[j] = p;
      }
    });
    for (int j = 0; j < n; ++j) {
      if (x.row(j).isZero(0.0)) continue;
      int p = above_from[j];
      if (is_top_[j]) {
        x.row(j) /= value[outer[j]];
        p = outer[j] + 1;
      }
      for (; p < outer[j + 1]; ++p) x.row(inner[p]) -= value[p] * x.row(j);
    }
    const auto backward = [&](int j) {
      const int first = outer[j];
      for (int p = first + 1; p < outer[j + 1]; ++p) x.row(j) -= value[p] * x.row(inner[p]);
      x.row(j) /= value[first];
    };
    for (auto k = top_.rbegin(); k != top_.rend(); ++k) backward(*k);
    parallel_chunks(subtree_count, 1, threads, [&](int, int at, int) {
      const std::vector<int>& nodes = subtrees_[at];
      for (auto k = nodes.rbegin(); k != nodes.rend(); ++k) backward(*k);
    });
  }

  [[nodiscard]] bool split() const { return !subtrees_.empty(); }

  std::vector<std::vector<int>> subtrees_;      // disjoint subtrees, heaviest first
  std::vector<int> top_;                        // the nodes above them, ascending
  std::vector<char> is_top_;                    // per node: in top_
  std::vector<std::vector<int>> top_subtrees_;  // of top_, side by side after subtrees_
  std::vector<int> top_rest_;                   // the rest of top_, after them
  Eigen::SparseMatrix<double> permuted_;        // P (a + diag(d)) Pᵀ, upper triangle
  std::vector<double> base_;                    // P a Pᵀ's values
  std::vector<Eigen::Index> diagonal_;          // where each vertex's diagonal lies in permuted_
  std::vector<double> factored_d_;              // d of the factor in place; empty if there is none
  FactorShape shape_;
};

}  // namespace

struct HeatSolver::Impl {
  const PreparedMesh& mesh;
  HeatOptions options;
  int threads = 1;
  Eigen::VectorXd areas;
  std::shared_ptr<const RayScene> rays;

  // What solve() changes: the numeric factor of stiffness + M H (its pattern and ordering come
  // from the analysis in the constructor, which keeps the permuted stiffness in the solver). One
  // solve at a time holds the mutex.
  std::mutex mutex;
  ParallelLLT solver;
  RayCache ray_cache;

  Impl(const PreparedMesh& m, std::shared_ptr<const RayScene> r, const HeatOptions& o)
      : mesh(m), options(o), threads(resolve_threads(o.threads)), rays(std::move(r)) {
    // METIS, the longest part, needs only the edges: the areas and the stiffness's values are
    // found beside it.
    Permutation ordering;
    Eigen::SparseMatrix<double> stiffness;
    run_both(
        threads,
        [&] {
          ordering = metis_inverse_permutation(m.edges, static_cast<int>(m.positions.rows()));
        },
        [&] {
          Eigen::MatrixX3d normals;
          vertex_normals_and_areas(m.positions, m.triangles, normals, areas);
          stiffness = cotangent_stiffness(m.positions, m.triangles, m.edges);
        });
    solver.analyze(stiffness, ordering);
    solver.plan(threads, solver.keep_shape());
  }
};

HeatSolver::HeatSolver(const PreparedMesh& mesh, const HeatOptions& options)
    : HeatSolver(mesh, nullptr, options) {}

HeatSolver::HeatSolver(const PreparedMesh& mesh, std::shared_ptr<const RayScene> rays,
                       const HeatOptions& options)
    : impl_(std::make_unique<Impl>(mesh, std::move(rays), options)) {}

HeatSolver::~HeatSolver() = default;

void HeatSolver::share_rays(std::shared_ptr<const RayScene> rays) { impl_->rays = std::move(rays); }

namespace {

// A segment between a joint and its parent, as the sphere mesh interpolates it: the radius goes
// linearly from one sphere's to the other's.
struct BoneSegment {
  int from, to;  // parent, child
  // The surfaces the segment crosses from `from`, as (parameter, +1 in / -1 out); a segment
  // between the joints of separate parts runs through the air.
  std::vector<std::pair<double, int>> crossings;
  bool walked = false;  // false: too many crossings to follow
};

// Ways from a vertex to a bone centre that its straight view misses are walked through
// overlapping shells only where the mesh has several parts (one shell seldom passes through
// itself, and each walk costs rays); bone segments are tried for the nearest few.
constexpr int segments_tried = 4;

// The point of the segment between the centres of a and b nearest to p, as its parameter in
// [0, 1] (0 at a).
double closest_parameter(const Eigen::Vector3d& p, const Sphere& a, const Sphere& b) {
  const Eigen::Vector3d ab = b.center - a.center;
  const double length2 = ab.squaredNorm();
  if (!(length2 > 0.0)) return 0.0;
  return std::clamp((p - a.center).dot(ab) / length2, 0.0, 1.0);
}

// The nearest bone each vertex sees from inside the mesh (the bone whose surface is closest among
// the `max_tests` nearest); ties share the vertex. A vertex that sees no bone centre looks for the
// nearest bone segment it sees (Baran and Popović test visibility to segments): a lower leg whose
// sphere centres hide behind a knee still sees the bone between them. It then takes its heat from
// the point it sees and is shared by the segment's two joints in proportion to where that point
// lies.
std::vector<NearestBones> nearest_visible_bones(const Eigen::MatrixX3d& v,
                                                const std::vector<Sphere>& bones,
                                                const std::vector<int>& centre_shells,
                                                const std::vector<BoneSegment>& segments_of_bones,
                                                const RayScene& rays, int max_tests,
                                                bool walk_centres, int threads, RayCache& cache) {
  constexpr int grain = 1024;
  const auto n = static_cast<int>(v.rows());
  const auto b = static_cast<int>(bones.size());
  const auto bs = static_cast<int>(segments_of_bones.size());
  const int tests = std::min(b, std::max(max_tests, 1));
  const int segment_tests = std::min(bs, segments_tried);
  std::vector<NearestBones> out(static_cast<std::size_t>(n));
  if (cache.centre.size() != static_cast<std::size_t>(n)) {
    cache.centre.assign(static_cast<std::size_t>(n),
                        Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
    cache.blocked.assign(static_cast<std::size_t>(n), 0);
  }
  // The bones' centres and radii as columns, so that the gaps of a vertex to all of them are
  // computed a packet at a time (sqrt is exact in SIMD as in scalar code: the same gaps).
  Eigen::ArrayXd cx(b), cy(b), cz(b), radius(b);
  for (int j = 0; j < b; ++j) {
    cx(j) = bones[j].center.x();
    cy(j) = bones[j].center.y();
    cz(j) = bones[j].center.z();
    radius(j) = bones[j].radius;
  }
  const bool finite_bones =
      cx.allFinite() && cy.allFinite() && cz.allFinite() && radius.allFinite();
  parallel_chunks(n, grain, threads, [&](int, int begin, int end) {
    Eigen::ArrayXd gap(b);
    std::vector<int> order(static_cast<std::size_t>(b));
    std::vector<double> segment_gap(static_cast<std::size_t>(bs));
    std::vector<int> segment_order(static_cast<std::size_t>(bs));
    const auto gaps_to = [&](const Eigen::Vector3d& p) {
      // (centre - p).norm() - radius, term for term as Eigen's norm of a 3-vector sums them.
      gap = ((cx - p.x()).square() + (cy - p.y()).square() + (cz - p.z()).square()).sqrt() - radius;
      // The first of the smallest gaps, as a scan that keeps the first smaller one finds it.
      // Between finite points and spheres no gap is NaN: the minimum is found in vectors, then
      // where it first is.
      int closest = 0;
      if (finite_bones && p.allFinite()) {
        const double smallest = gap.minCoeff();
        while (gap[closest] != smallest) ++closest;
        return closest;
      }
      for (int j = 1; j < b; ++j) {
        if (gap[j] < gap[closest]) closest = j;
      }
      return closest;
    };
    // Most vertices see their closest bone, alone: one ray and no sorting. Those rays go to
    // Embree as one stream; the other vertices take the sorted search below.
    std::vector<int> closest_of(static_cast<std::size_t>(end - begin));
    // A segment's index in the stream; -1 none (no ray needed), `cached` the cache's answer.
    constexpr int cached = -2;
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
      alone[local] = (gap <= limit).count() == 1;
      const Eigen::Vector3d to = bones[closest].center - p;
      const double length = to.norm();
      if (alone[local] && length > 1e-9) {
        if (cache.centre[i] == bones[closest].center) {
          segment_of[local] = cached;
        } else {
          segment_of[local] = static_cast<int>(segments.size());
          segments.push_back({p, to / length, 1e-5, length * (1.0 - 1e-6)});
        }
      }
    }
    std::vector<char> blocked(segments.size());
    rays.occluded(segments, blocked);
    for (int i = begin; i < end; ++i) {
      const int local = i - begin;
      if (segment_of[local] < 0) continue;
      cache.centre[i] = bones[closest_of[local]].center;
      cache.blocked[i] = blocked[segment_of[local]];
    }
    const auto blocked_way = [&](int local) {
      const int at = segment_of[local];
      return at == cached ? cache.blocked[begin + local] != 0 : at >= 0 && blocked[at] != 0;
    };

    // A bone centre is visible from inside when nothing is in the way, or (on a model of
    // overlapping shells, for the nearest few) when the way to it stays inside their union.
    const auto visible_centre = [&](const Eigen::Vector3d& p, int j, bool walk) {
      const Eigen::Vector3d to = bones[j].center - p;
      const double length = to.norm();
      if (length <= 1e-9) return true;
      return !rays.occluded(p, to / length, 1e-5, length * (1.0 - 1e-6)) ||
             (walk && rays.inside_way(bones[j].center, centre_shells[j], p, 1e-5));
    };
    for (int i = begin; i < end; ++i) {
      const int local = i - begin;
      NearestBones& near = out[i];
      const Eigen::Vector3d p = v.row(i);
      if (alone[local] && !blocked_way(local)) {
        near.bone[near.count++] = closest_of[local];
      } else {
        gaps_to(p);
        std::iota(order.begin(), order.end(), 0);
        std::partial_sort(order.begin(), order.begin() + tests, order.end(), [&](int x, int y) {
          return gap[x] < gap[y] || (gap[x] == gap[y] && x < y);
        });
        double found_gap = 0.0;
        for (int k = 0; k < tests; ++k) {
          const int j = order[k];
          if (near.count > 0 && gap[j] > found_gap + 1e-9) break;
          if (!visible_centre(p, j, walk_centres)) continue;
          if (near.count == 0) found_gap = gap[j];
          if (near.count < 4) near.bone[near.count++] = j;
        }
      }
      near.seen = near.count > 0;
      if (near.seen) {
        for (int k = 0; k < near.count; ++k) near.share[k] = 1.0 / near.count;
        near.distance = (bones[near.bone[0]].center - p).norm();
        continue;
      }
      // No centre in sight: the nearest visible point of a segment, segments nearest first (by
      // the gap to the surface the sphere mesh interpolates between their spheres).
      for (int k = 0; k < bs; ++k) {
        const Sphere& a = bones[segments_of_bones[k].from];
        const Sphere& c = bones[segments_of_bones[k].to];
        const double t = closest_parameter(p, a, c);
        segment_gap[k] = (p - (a.center + t * (c.center - a.center))).norm() -
                         (a.radius + t * (c.radius - a.radius));
      }
      std::iota(segment_order.begin(), segment_order.end(), 0);
      std::partial_sort(segment_order.begin(), segment_order.begin() + segment_tests,
                        segment_order.end(), [&](int x, int y) {
                          return segment_gap[x] < segment_gap[y] ||
                                 (segment_gap[x] == segment_gap[y] && x < y);
                        });
      for (int k = 0; k < segment_tests && !near.seen; ++k) {
        const BoneSegment& seg = segments_of_bones[segment_order[k]];
        if (!seg.walked || centre_shells[seg.from] < 0) continue;
        const Sphere& a = bones[seg.from];
        const Sphere& c = bones[seg.to];
        // The nearest point first, then the middle (the ends are the centres, already out of
        // sight).
        const double nearest_t = closest_parameter(p, a, c);
        for (const double t : {nearest_t, 0.5}) {
          if (t <= 0.0 || t >= 1.0) continue;
          // Only a point inside (the shells around the parent's centre, and those the segment
          // enters less those it leaves on the way there), on a way that stays inside.
          int shells = centre_shells[seg.from];
          for (const auto& [at, step] : seg.crossings) {
            if (at < t) shells += step;
          }
          const Eigen::Vector3d q = a.center + t * (c.center - a.center);
          if (!rays.inside_way(q, shells, p, 1e-5)) continue;
          near.bone = {seg.from, seg.to, 0, 0};
          near.share = {1.0 - t, t, 0.0, 0.0};
          near.count = 2;
          near.distance = (q - p).norm();
          near.seen = true;
          break;
        }
      }
      if (!near.seen) {
        near.bone[0] = closest_of[local];
        near.share[0] = 1.0;
        near.count = 1;
        near.distance = (bones[near.bone[0]].center - p).norm();
      }
    }
  });
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The bones in depth-first preorder of the forest `parent` describes (roots and children in
// index order), or in index order where there is no forest (or what is given is not one).
std::vector<int> depth_first_order(const std::vector<int>& parent, int count) {
  std::vector<int> order(static_cast<std::size_t>(count));
  std::iota(order.begin(), order.end(), 0);
  if (parent.size() != static_cast<std::size_t>(count)) return order;
  std::vector<int> first_child(static_cast<std::size_t>(count), -1);
  std::vector<int> next_sibling(static_cast<std::size_t>(count), -1);
  std::vector<int> roots;
  for (int j = count - 1; j >= 0; --j) {  // backwards, so that lists come out in index order
    const int p = parent[j];
    if (p < 0 || p >= count || p == j) continue;
    next_sibling[j] = first_child[p];
    first_child[p] = j;
  }
  for (int j = 0; j < count; ++j) {
    if (parent[j] < 0 || parent[j] >= count || parent[j] == j) roots.push_back(j);
  }
  std::vector<char> placed(static_cast<std::size_t>(count), 0);
  std::vector<int> stack;
  std::size_t at = 0;
  for (const int root : roots) {
    stack.push_back(root);
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      if (placed[j]) continue;
      placed[j] = 1;
      order[at++] = j;
      // Children pushed last first, so the first child comes off the stack next.
      std::vector<int> children;
      for (int c = first_child[j]; c >= 0; c = next_sibling[c]) children.push_back(c);
      for (auto c = children.rbegin(); c != children.rend(); ++c) stack.push_back(*c);
    }
  }
  if (at != static_cast<std::size_t>(count)) std::iota(order.begin(), order.end(), 0);  // a cycle
  return order;
}

}  // namespace

HeatWeights HeatSolver::solve(const std::vector<Sphere>& bones, const Progress& progress) const {
  return solve(bones, {}, progress);
}

HeatWeights HeatSolver::solve(const std::vector<Sphere>& bones, const std::vector<int>& parent,
                              const Progress& progress) const {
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
  if (!s.rays) {
    s.rays = std::make_shared<const RayScene>(s.mesh.positions, s.mesh.triangles, s.threads);
  }
  if (!s.rays->ok()) {
    out.error = s.rays->error();
    return out;
  }
  if (!parent.empty() && parent.size() != bones.size()) {
    out.error = "one parent per bone is needed";
    return out;
  }

  auto start = std::chrono::steady_clock::now();
  // Where each bone lies among the shells, and where its segment crosses them, once for all
  // vertices.
  std::vector<int> centre_shells(static_cast<std::size_t>(b));
  for (int j = 0; j < b; ++j) centre_shells[j] = s.rays->shells_around(bones[j].center);
  std::vector<BoneSegment> segments;
  for (int j = 0; j < static_cast<int>(parent.size()); ++j) {
    if (parent[j] < 0 || parent[j] >= b || parent[j] == j) continue;
    BoneSegment seg{parent[j], j, {}, false};
    seg.walked = s.rays->crossings(bones[parent[j]].center, bones[j].center, seg.crossings);
    segments.push_back(std::move(seg));
  }
  std::vector<NearestBones> nearest = nearest_visible_bones(
      v, bones, centre_shells, segments, *s.rays, s.options.max_visibility_tests,
      s.mesh.part_count > 1, s.threads, s.ray_cache);
  if (std::any_of(nearest.begin(), nearest.end(), [](const NearestBones& x) { return !x.seen; })) {
    out.stats.reached_vertices = reach_along_surface(s.mesh.triangles, nearest);
  }
  Eigen::VectorXd heat(n);
  const std::vector<double> spacing =
      s.options.reach > 0.0 ? bone_spacing(bones) : std::vector<double>{};
  for (int i = 0; i < n; ++i) {
    if (!nearest[i].seen && !nearest[i].reached) ++out.stats.unseen_vertices;
    double d = nearest[i].distance;
    for (int k = 0; k < nearest[i].count && !spacing.empty(); ++k) {
      d = std::min(d, s.options.reach * spacing[nearest[i].bone[k]]);
    }
    d = std::max(d, s.options.min_distance);
    heat(i) = nearest[i].reached ? 0.0 : 1.0 / (d * d);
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
  const int lanes = vector_lanes(s.options.vector_lanes);
  s.solver.factorize_parallel(mh, s.threads, lanes);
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
  const Eigen::SparseMatrix<double>& factor = s.solver.matrixL().nestedExpression();
  const auto& permutation = s.solver.permutationP();
  // Bones go into blocks in depth-first order of their forest, so a block holds a limb or two
  // rather than bones from all over: its right-hand sides are then non-zero only in a few
  // subtrees of the elimination tree, and the forward solve skips the rest.
  const std::vector<int> order = depth_first_order(parent, b);
  struct Block {
    int first, width;
  };
  // A block per thread, each with a workspace of its own, in the widest blocks (16 bones, else
  // 8, else 4) whose workspaces fit the budget together; beyond that (a 16-wide workspace is
  // 13 MB at 100k vertices, and a phone has 6 to 8 cores) blocks of 16 one after another, each
  // on every thread over the subtrees of the elimination tree. Narrower blocks traverse the
  // factor more often, but each thread keeps to its own: at 100k vertices on 2 threads, blocks
  // of 8 solve in less than half the time the tree takes.
  const auto fits = [&](int width) {
    const int concurrent = std::min(s.threads, (b + width - 1) / width);
    return concurrent * static_cast<double>(width) * sizeof(double) * n <=
           s.options.solve_workspace_bytes;
  };
  int widest = 16;
  while (widest > 4 && !fits(widest)) widest /= 2;
  const bool tree = s.solver.split() && s.threads > 1 && !fits(widest);
  if (tree) widest = 16;
  std::vector<Block> blocks;
  for (int first = 0; first < b;) {
    const int left = b - first;
    int width = widest;
    while (width > 4 && left <= width / 2) width /= 2;
    blocks.push_back({first, std::min(width, left)});
    first += width;
  }
  std::vector<int> above_from;
  std::vector<int> position(static_cast<std::size_t>(b));  // of each bone in `order`
  for (int k = 0; k < b; ++k) position[order[k]] = k;
  // The right-hand sides' non-zeros, by block (a counting sort), so that the nearest bones (72
  // bytes a vertex) are gone before the weights and the workspaces are made.
  struct Entry {
    int row, column;  // permuted row, column in the block
    double value;
  };
  std::vector<int> block_of(static_cast<std::size_t>(b));  // by position in `order`
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    for (int j = 0; j < blocks[k].width; ++j) block_of[blocks[k].first + j] = static_cast<int>(k);
  }
  std::vector<int> entries_from(blocks.size() + 1, 0);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < nearest[i].count; ++k) {
      ++entries_from[block_of[position[nearest[i].bone[k]]] + 1];
    }
  }
  for (std::size_t k = 0; k < blocks.size(); ++k) entries_from[k + 1] += entries_from[k];
  std::vector<Entry> entries(static_cast<std::size_t>(entries_from.back()));
  std::vector<int> first_bone(static_cast<std::size_t>(n));
  {
    std::vector<int> fill(entries_from.begin(), entries_from.end() - 1);
    for (int i = 0; i < n; ++i) {
      first_bone[i] = nearest[i].bone[0];
      for (int k = 0; k < nearest[i].count; ++k) {
        const int at = position[nearest[i].bone[k]];
        const int block = block_of[at];
        entries[fill[block]++] = {permutation.indices()(i), at - blocks[block].first,
                                  mh(i) * nearest[i].share[k]};
      }
    }
  }
  std::vector<NearestBones>().swap(nearest);
  out.weights.resize(n, b);
  prefer_huge_pages(out.weights);
  const auto solve_bones = [&](int block_index, auto& x) {
    const Block& block = blocks[block_index];
    prefer_huge_pages(x);
    x.setZero();
    for (int e = entries_from[block_index]; e < entries_from[block_index + 1]; ++e) {
      x(entries[e].row, entries[e].column) = entries[e].value;
    }
    if (tree) {
      s.solver.solve_parallel(x, s.threads, above_from);
    } else {
      solve_block(factor, x, lanes);
    }
    // The most negative value, kept column by column so that the comparisons do not wait on
    // each other, then over the columns. Only a value below the starting +0 replaces it (NaN and
    // -0 never do), so the minimum is the same in any order. The columns past the block's
    // width have zero right-hand sides, so their solution is zero and changes nothing.
    constexpr int width = std::remove_reference_t<decltype(x)>::ColsAtCompileTime;
    std::array<double, width> low{};
    // Each row takes the block's columns side by side, in the order of `order`, rather than
    // spread over the bones' own columns: a block then writes each row's cache lines once, not
    // all of them. The scaling puts them in place.
    const double* solved = x.data();
    for (int i = 0; i < n; ++i) {
      const double* row = solved + static_cast<std::ptrdiff_t>(permutation.indices()(i)) * width;
      float* w = out.weights.row(i).data() + block.first;
      for (int j = 0; j < block.width; ++j) w[j] = static_cast<float>(row[j]);
      for (int j = 0; j < width; ++j) low[j] = row[j] < low[j] ? row[j] : low[j];
    }
    double lowest = 0.0;
    for (const double l : low) lowest = std::min(lowest, l);
    return lowest;
  };
  // Each block's most negative value, combined in block order afterwards. Each thread takes the
  // next block as it comes free (a block's columns are the same whoever solves them), into its
  // own workspace; the calling thread reports progress after each block it solves, and a cancel
  // stops the blocks not yet taken.
  std::vector<double> lowest(blocks.size(), 0.0);
  const auto block_count = static_cast<int>(blocks.size());
  const int workers = tree ? 1 : std::clamp(s.threads, 1, block_count);
  // One workspace per worker for each width (a map over one buffer shared by the widths was
  // slower: Eigen then knows less about the rows), made when a block of that width first comes.
  struct Workspace {
    RowBlock<16> x16;
    RowBlock<8> x8;
    RowBlock<4> x4;
  };
  std::vector<Workspace> workspace(static_cast<std::size_t>(workers));
  std::atomic<int> next{0};
  std::atomic<int> solved_columns{0};
  std::atomic<bool> cancelled{false};
  const std::thread::id caller = std::this_thread::get_id();
  parallel_chunks(workers, 1, workers, [&](int slot, int, int) {
    for (int k = next++; k < block_count && !cancelled; k = next++) {
      const Block& block = blocks[k];
      Workspace& w = workspace[slot];
      if (block.width > 8) {
        w.x16.resize(n, 16);
        lowest[k] = solve_bones(k, w.x16);
      } else if (block.width > 4) {
        w.x8.resize(n, 8);
        lowest[k] = solve_bones(k, w.x8);
      } else {
        w.x4.resize(n, 4);
        lowest[k] = solve_bones(k, w.x4);
      }
      const int solved = solved_columns += block.width;
      if (progress && solved < b && std::this_thread::get_id() == caller &&
          !progress(0.3 + 0.7 * solved / b)) {
        cancelled = true;
      }
    }
  });
  if (cancelled || (progress && !progress(1.0))) {
    out.cancelled = true;
    return out;
  }
  for (double l : lowest) out.stats.min_weight = std::min(out.stats.min_weight, l);

  // Clamp the small negative values cotangent weights allow on obtuse triangles, then make every
  // row a partition of unity again.
  constexpr int grain = 2048;
  std::vector<double> sum_error(static_cast<std::size_t>(chunk_count(n, grain)), 0.0);
  parallel_chunks(n, grain, s.threads, [&](int chunk, int begin, int end) {
    std::vector<float> scratch(4 * static_cast<std::size_t>(b));
    sum_error[chunk] = normalise_rows(out.weights.data(), b, begin, end, first_bone.data(),
                                      position.data(), scratch.data(), lanes);
  });
  for (double e : sum_error) out.stats.max_sum_error = std::max(out.stats.max_sum_error, e);
  out.times.solve = seconds_since(start);
  return out;
}

}  // namespace posable::rigging
