#pragma once
// The tips of a shape's protrusions (feet, hands, a head, a tail's end, horns, the arms of an
// octopus, the legs of a stool): what a person wants a handle on first.

#include <array>
#include <vector>

#include <rigging/prepare.h>

namespace posable::rigging {

struct ExtremityOptions {
  /// A tip must stand out: the geodesic distance from its group's middle falls by at least this
  /// much (relative to the group's bounding-box diagonal) along every path from the tip to a
  /// farther point. This is the persistence of the tip as a maximum of that distance.
  double min_prominence = 0.025;
  /// Of tips closer together than this (relative to the same diagonal), only the most prominent
  /// is kept: the toes of one foot are one tip.
  double min_separation = 0.08;
  /// A tip must also stand out by this many times the mean local half width of what stands out
  /// with it (the vertices above the level where its maximum joins a higher one, weighted by
  /// area): a limb's end is long for its width, a bump on a broad back is not. 0 keeps every tip
  /// the persistence allows.
  double min_length = 0.5;
};

struct Extremity {
  int vertex = 0;
  double prominence = 0.0;  // persistence over the group's diagonal
};

/// The tips of protrusions, by increasing vertex. Distances run along `pairs` (mesh edges and the
/// bridges between parts, each pair once) from the vertex nearest each connected group's
/// centroid; a tip is a maximum of that distance whose persistence (for the group's farthest
/// point, its distance from the middle) is at least the prominence and the length for its width
/// (`half_width` and `area`: per vertex, the radius of the largest ball inside the shape touching
/// it, finite, and its share of the surface), and farther than the separation from every more
/// prominent tip. The group's farthest point needs no length. Deterministic; linear in the pairs
/// up to a log factor (and the number of tips squared).
std::vector<Extremity> extremities(const PreparedMesh& mesh,
                                   const std::vector<std::array<int, 2>>& pairs,
                                   const std::vector<double>& half_width,
                                   const Eigen::VectorXd& area,
                                   const ExtremityOptions& options = {});

}  // namespace posable::rigging
