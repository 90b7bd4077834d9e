#pragma once
// Sphere-mesh approximation by edge collapse under the spherical quadric error metric (Thiery,
// Guy and Boubekeur 2013). The full collapse history is recorded once per model, so the spheres
// and their adjacency at any count come out of it without collapsing again.

#include <array>
#include <string>
#include <vector>

#include <rigging/prepare.h>
#include <rigging/progress.h>
#include <rigging/sphere_quadric.h>

namespace posable::rigging {

struct SphereMeshOptions {
  /// Weight of each vertex's pull towards the medial point under it (the middle of the inner
  /// chord along its normal), relative to the plane terms of its area. Keeps flat and singular
  /// patches well posed and scale-free.
  double regularization = 1e-2;
  /// Vertices of different parts closer than this (relative to the bounding-box diagonal) become
  /// collapse candidates, so touching or nearly touching pieces join into one rig.
  double bridge_distance = 0.02;
  /// Tips of protrusions (feet, hands, a head, horns, a tail's end, the legs of a stool) are the
  /// maxima of the distance along the surface (and the bridges between parts) from the middle of
  /// their group that stand out by at least this much, relative to the group's bounding-box
  /// diagonal (their persistence). 0 takes every maximum; a value above 1 finds none.
  double tip_prominence = 0.025;
  /// Of tips closer together than this (relative to the same diagonal), only the most prominent
  /// is kept: the toes of one foot make one tip, and a foot one handle.
  double tip_separation = 0.08;
  /// A tip must also stand out by this many times the mean local half width of what stands out
  /// with it (the surface above the level where it joins a farther maximum): a limb's end is long
  /// for its width, a bump on a broad back is not. The limb ends of the quality bench's models
  /// stand out by 1.1 times that width or more (the fox's ear, whose persistence ends between
  /// its ears, and the horned quadruped's snout), the bump on the fox's back by 0.39 and the
  /// crown of its head (the one tip its head has) by 0.76; --tips and --stability are the same
  /// for any value from 0.4 to 0.75. 0: by the prominence alone.
  double tip_length = 0.5;
  /// Weight of each tip's planes relative to the area of the patch whose sphere holds it. Small
  /// limbs have little area, so the plain metric merges them into the body first; with their tips
  /// this heavy, the sphere holding a tip keeps touching the limb's end (inside the cone of a
  /// pointed tip or behind a blunt one, at any radius), and merging it into the body costs this
  /// weight times the merged area times the limb's length squared. 0: the plain metric.
  double tip_weight = 2.0;
  /// How much later two spheres that each hold a tip merge: their error is multiplied by this in
  /// the collapse order, so two limbs keep a sphere each while the body is simplified. 1: never
  /// later.
  double tip_protection = 100.0;
  /// Two spheres that each hold a tip merge later still by the square of the distance between
  /// their most prominent tips over this many times the merged patch's mean local half width,
  /// where that is above 1: tips within a limb's width of each other are one end of it, tips many
  /// widths apart are two limbs (a head and a hip, two feet), and a sphere holding both stands
  /// for neither. The rigs' tips hardly depend on it: the quality bench's models keep the same
  /// tips for any value from 0.1 to 8. 0: by tip_protection alone.
  double tip_spread = 1.0;
  /// A sphere that holds no tip but touches three or more spheres that do is where limbs meet (a
  /// trunk, a head carrying horns). Merging it into one limb's tip sphere hands that limb's
  /// handle to the body, so the merge comes later by the square of the junction's mean local half
  /// width over this many times the tip sphere's, where that is above 1: the body then joins
  /// another part of the body, or the one limb as wide as itself. With it the horned quadruped,
  /// the octopus and stool.glb have a bone per tip at limbs + 1 handles for any value from 0.25
  /// to 1.5, and lose one again from 2; from 0.6 up no other count from limbs + 1 to 40 loses a
  /// tip but the fox's 9, at any value (the robot's 14 is whole from 0.6 to 1.2). 0: no charge.
  double junction_width = 1.0;
  /// Stop once this many spheres remain (1 records the whole history).
  int stop_at = 1;
  /// Threads for the ray queries and the first costs (0: one per hardware thread). The collapses
  /// themselves run in order on the calling thread; the history is the same for any count.
  int threads = 0;
};

/// One collapse: sphere `removed` merges into sphere `kept`, which becomes `sphere`.
struct CollapseStep {
  int kept = 0;
  int removed = 0;
  Sphere sphere;
  double cost = 0.0;
};

struct CollapseHistory {
  std::vector<Sphere> initial;                 // one per welded vertex
  std::vector<std::array<int, 2>> candidates;  // mesh edges and bridges, welded vertex pairs
  std::vector<CollapseStep> steps;             // in order
  std::vector<int> tips;                       // welded vertices at the tips of protrusions
  std::vector<double> tip_prominence;          // per tip, relative to its group's diagonal
  /// Per welded vertex: the middle of its inner chord (the centre of the largest ball inside the
  /// shape touching the surface there), non-finite where the width rays leave an open surface.
  std::vector<Eigen::Vector3d> medial;
  int bridges = 0;
  bool cancelled = false;
  std::string error;  // set (and the history empty) when the ray queries could not be set up
  double width_seconds = 0.0;     // inner widths (rays) and quadrics
  double collapse_seconds = 0.0;  // candidates and the collapses

  [[nodiscard]] int max_count() const { return static_cast<int>(initial.size()); }
  /// Spheres left after the last step: one per group of parts that no candidate joins.
  [[nodiscard]] int min_count() const { return max_count() - static_cast<int>(steps.size()); }
};

/// Spheres at one level of the history and their adjacency.
struct SphereMesh {
  std::vector<Sphere> spheres;
  std::vector<std::array<int, 2>> edges;  // sphere pairs, each once, smaller index first
  std::vector<int> sphere_of;             // welded vertex -> sphere
  /// Per sphere: the prominence of the most prominent tip it holds (relative to its group's
  /// diagonal), 0 where it holds none.
  std::vector<double> tip_prominence;
};

/// Records the collapse history of a prepared mesh. Any thread; reports progress (on the calling
/// thread) and can be cancelled (the history is then marked cancelled and incomplete).
CollapseHistory build_collapse_history(const PreparedMesh& mesh,
                                       const SphereMeshOptions& options = {},
                                       const Progress& progress = {});

/// The sphere mesh with `count` spheres, clamped to [min_count, max_count]. Linear in the size
/// of the history; any thread.
SphereMesh sphere_mesh_at(const CollapseHistory& history, int count);

}  // namespace posable::rigging
