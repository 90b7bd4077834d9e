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
  /// Bones tested for visibility per vertex, nearest first; a vertex that sees none of them takes
  /// the bones of the nearest seen vertex along the surface (reached), or where its part has none,
  /// its nearest bone (unseen).
  int max_visibility_tests = 16;
  /// Smallest distance used in H = 1/d², relative to the bounding-box diagonal.
  double min_distance = 1e-3;
  /// The reach of the heat: d in H = 1/d² is at most this many times the distance from the
  /// vertex's bone to the nearest other bone. Heat spreads about d along the surface, so where
  /// bones lie closer together than the limb is thick (many handles) each bone's weight would
  /// otherwise cover many of its neighbours' cells, more than a skin of 8 influences can carry.
  /// Where bones lie farther apart, nothing changes. 0: unbounded (Baran and Popović's H).
  double reach = 0.3;
  /// Threads for the nearest-bone search and the solves (0: one per hardware thread). The
  /// weights are the same, bit for bit, for any count.
  int threads = 0;
  /// Memory the solves may take for workspaces (bytes). Blocks of bones are solved one per
  /// thread, each in a workspace of 16 columns of doubles per vertex, or 8, or 4, the widest
  /// whose workspaces fit together; beyond that, blocks of 16 one at a time on every thread
  /// (slower, and memory that does not grow with the thread count). The weights are the same
  /// either way.
  double solve_workspace_bytes = 16.0 * 1024 * 1024;
  /// Doubles per vector in the factorization, the solves and the scaling: 0 the widest the
  /// processor has (on x86-64 8 with AVX-512, 4 with AVX, else 2); 2, 4 or 8 ask for that width
  /// where the processor has it (the next narrower where not). The weights are the same, bit for
  /// bit, for any; this is there so that tests can show it.
  int vector_lanes = 0;
};

/// One row per vertex, one column per bone; rows are what skinning reads, so they are contiguous.
using WeightMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Where a solve spent its time, in seconds.
struct HeatTimes {
  double nearest = 0.0;  // nearest visible bone of every vertex (distances and rays)
  double factor = 0.0;   // numeric factorization of L + M H
  double solve = 0.0;    // the solves for every bone, clamping and normalizing
};

struct HeatWeights {
  WeightMatrix weights;  // welded vertices x bones; non-negative, rows sum to 1
  WeightStats stats;
  HeatTimes times;
  std::string error;
  bool cancelled = false;
  [[nodiscard]] bool ok() const { return error.empty() && !cancelled; }
};

class RayScene;

/// The per-mesh part of the solve (Laplacian, areas, ray queries, symbolic factorization), built
/// once and reused for every set of bones.
///
/// The solver keeps a reference to `mesh`, which must outlive it (Rigger keeps both in one
/// state). Construction takes the time of the fill-reducing ordering (METIS); any thread.
class HeatSolver {
 public:
  explicit HeatSolver(const PreparedMesh& mesh, const HeatOptions& options = {});
  /// Shares a ray scene already built over `mesh` (as Rigger does with the collapse history's)
  /// instead of building another; the solver keeps it alive. Null builds one at the first solve,
  /// unless share_rays() gives one before.
  HeatSolver(const PreparedMesh& mesh, std::shared_ptr<const RayScene> rays,
             const HeatOptions& options = {});
  ~HeatSolver();
  HeatSolver(const HeatSolver&) = delete;
  HeatSolver& operator=(const HeatSolver&) = delete;

  /// Takes a ray scene built over `mesh` after construction (Rigger builds it beside the
  /// analysis). Not while a solve runs.
  void share_rays(std::shared_ptr<const RayScene> rays);

  /// Weights of `bones` (spheres: the nearest bone is the one whose surface is closest, its heat
  /// uses the distance to its centre) on every welded vertex.
  ///
  /// Any thread. Calls share one factorization workspace, so concurrent calls run one after the
  /// other. Each call uses up to HeatOptions::threads threads; `progress` is called on the calling
  /// thread only.
  HeatWeights solve(const std::vector<Sphere>& bones, const Progress& progress = {}) const;

  /// The same for bones joined into a forest (`parent[j]` is j's parent, -1 for roots; one per
  /// bone). A vertex that sees no bone centre from inside takes its heat from the nearest point
  /// it sees on a segment between a joint and its parent (Baran and Popović test visibility to
  /// bone segments), shared by the two joints in proportion to where that point lies.
  HeatWeights solve(const std::vector<Sphere>& bones, const std::vector<int>& parent,
                    const Progress& progress = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace posable::rigging
