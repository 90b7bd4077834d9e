#pragma once
// What each rigging phase did and how long it took, for reports and status lines.

#include <string>
#include <vector>

namespace posable::rigging {

struct PreparationReport {
  int input_vertices = 0;
  int input_triangles = 0;
  int welded_vertices = 0;
  int triangles = 0;                // after cleaning
  int degenerate_triangles = 0;     // dropped: repeated index or zero area
  int duplicate_triangles = 0;      // dropped: same three vertices as another
  int unreferenced_vertices = 0;    // in no triangle; skinned like their nearest welded vertex
  int non_manifold_edges = 0;       // edges with more than two triangles (kept)
  int boundary_edges = 0;           // open edges (kept)
  int parts = 0;                    // connected parts of the welded mesh
  int bridges = 0;                  // candidate pairs joining different parts
  int groups = 0;                   // parts still apart after bridging: the fewest handles
  double scale = 1.0;               // model units per normalized unit
  double preprocess_seconds = 0.0;  // all of Rigger::create: the phases below
  // Its phases. The heat solver's set-up runs beside the widths and collapses where there are
  // two threads or more, so the phases may add up to more than the whole.
  double prepare_seconds = 0.0;   // welding, cleaning, parts
  double scene_seconds = 0.0;     // the ray-query BVH
  double width_seconds = 0.0;     // inner widths (rays) and quadrics
  double collapse_seconds = 0.0;  // candidates and the collapse history
  double solver_seconds = 0.0;    // Laplacian and fill-reducing ordering (METIS)
  int threads = 1;                // threads it used
};

struct WeightStats {
  double max_sum_error = 0.0;  // max |sum of weights - 1| before truncation
  double min_weight = 0.0;     // most negative solver value before clamping
  double max_dropped = 0.0;    // largest weight mass lost by keeping 8 per vertex (the skin)
  double mean_dropped = 0.0;
  // Weight mass cut from a joint's stray islands (pieces of its region, in a part of the mesh,
  // where it is nowhere the largest weight, apart from those where it is), after the limit: the
  // largest at a vertex, and the mean over the welded vertices.
  double max_cut_as_islands = 0.0;
  double mean_cut_as_islands = 0.0;
  int vertices_with_more_than_4 = 0;  // with more than 4 weights of at least 0.001
  int vertices_over_limit = 0;        // with more than 8 weights of at least 0.001
  int reached_vertices = 0;  // saw no bone from inside; took a seen vertex's along the surface
  int unseen_vertices = 0;   // saw none, nor reached a vertex that does; took their nearest one
  int unseen_parts = 0;
};

struct RigReport {
  int requested_handles = 0;
  int handles = 0;
  int roots = 0;
  double rig_seconds = 0.0;      // spheres from the history and the skeleton
  double skin_seconds = 0.0;     // bone-heat weights: the three parts below
  double nearest_seconds = 0.0;  // nearest visible bone of every vertex
  double factor_seconds = 0.0;   // factorization of the heat equation
  double solve_seconds = 0.0;    // solves for every bone, normalization
  double post_seconds = 0.0;     // the 8-influence skin on the input vertices
  int threads = 1;               // threads it used
  WeightStats weights;
  std::vector<std::string> notes;  // things a person should know (clamped counts, fallbacks)
};

}  // namespace posable::rigging
