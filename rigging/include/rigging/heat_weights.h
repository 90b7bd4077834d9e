#pragma once
// Bone-heat skinning weights (Baran and Popović 2007) on a prepared mesh: for every bone i,
// (-Δ + H) w_i = H p_i, where Δ is the cotangent Laplacian with barycentric vertex areas, H the
// heat each vertex receives from its nearest bone that it sees from inside the mesh (H = 1/d²), and
// p_i = 1 on the vertices whose nearest visible bone is i. The system is solved in its symmetric
// positive definite form (L + M H) w_i = M H p_i, factored once for all bones.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <rigging/prepare.h>
#include <rigging/progress.h>
#include <rigging/report.h>
#include <rigging/sphere_quadric.h>

namespace posable::rigging {

struct HeatOptions {
  /// Bones tested for visibility per vertex, nearest first; beyond them a vertex that sees none
  /// takes its nearest bone (and counts as unseen).
  int max_visibility_tests = 16;
  /// Smallest distance used in H = 1/d², relative to the bounding-box diagonal.
  double min_distance = 1e-3;
};

/// One row per vertex, one column per bone; rows are what skinning reads, so they are contiguous.
using WeightMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct HeatWeights {
  WeightMatrix weights;  // welded vertices x bones; non-negative, rows sum to 1
  WeightStats stats;
  std::string error;
  bool cancelled = false;
  [[nodiscard]] bool ok() const { return error.empty() && !cancelled; }
};

/// The per-mesh part of the solve (Laplacian, areas, ray queries, symbolic factorization), built
/// once and reused for every set of bones. One thread at a time may call solve().
class HeatSolver {
 public:
  explicit HeatSolver(const PreparedMesh& mesh, const HeatOptions& options = {});
  ~HeatSolver();
  HeatSolver(const HeatSolver&) = delete;
  HeatSolver& operator=(const HeatSolver&) = delete;

  /// Weights of `bones` (spheres: the nearest bone is the one whose surface is closest, its heat
  /// uses the distance to its centre) on every welded vertex.
  HeatWeights solve(const std::vector<Sphere>& bones, const Progress& progress = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace posable::rigging
