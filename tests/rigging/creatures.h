#pragma once
// Creatures and furniture built in code for the rig-quality tests and benchmark: limbs of known
// tips and thickness. The creatures are one watertight surface each (a smooth union of tapered
// capsules, polygonized on a grid); the furniture is made of separate closed parts, as modelled
// furniture is.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "shapes.h"

namespace posable::rigging::test {

struct Creature {
  std::string name;
  Shape shape;
  std::vector<Eigen::Vector3d> tips;  // one point per limb tip, on or next to the surface
  std::vector<std::string> tip_names;
  [[nodiscard]] int limbs() const { return static_cast<int>(tips.size()); }
};

/// A biped like a T-rex: long tail thinning to a point, two big legs, two tiny arms, a head on a
/// neck (6 tips).
Creature biped_with_tiny_arms();
/// A quadruped with two thin horns and a tail (4 feet, tail, snout, 2 horns: 8 tips).
Creature horned_quadruped();
/// An insect: 6 bent legs, head and abdomen (8 tips).
Creature insect();
/// An octopus: 8 curled arms thinning to points around a mantle (8 tips).
Creature octopus();
/// A stool of four separate parts: a round seat and three splayed legs (3 feet).
Creature three_legged_stool();
/// A table of five separate boxes: the top and four legs (4 feet).
Creature table();
/// A chair of separate parts: seat, four legs, two back posts and a top rail (4 feet and the
/// top of the back).
Creature chair();

/// All of the above.
std::vector<Creature> all_creatures();

/// The input vertex nearest to `p`.
int nearest_vertex(const Shape& shape, const Eigen::Vector3d& p);

/// Tips found from the shape alone: in each connected part, the vertices farthest along the
/// surface from the part's middle among all within `radius` of them (relative to the bounding-box
/// diagonal), farther than `min_reach` from the middle (relative too). For meshes that come
/// without named tips (scans); each part of more than `min_part` of the vertices counts.
std::vector<Eigen::Vector3d> geodesic_tips(const Shape& shape, double radius, double min_reach,
                                           double min_part = 0.01);

}  // namespace posable::rigging::test
