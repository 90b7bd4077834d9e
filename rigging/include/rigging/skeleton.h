#pragma once
// The bone hierarchy of a sphere mesh: a spanning forest over the spheres' adjacency, one tree per
// connected group, rooted at a central, large sphere so a person posing it starts from the body.

#include <vector>

#include <rigging/sphere_mesh.h>

namespace posable::rigging {

struct Skeleton {
  std::vector<int> parent;     // per joint, -1 for roots; parents come before children
  std::vector<Sphere> joints;  // rest position (sphere centre) and radius
  std::vector<int> sphere_of;  // joint -> sphere of the sphere mesh
  std::vector<int> joint_of;   // sphere -> joint
  int roots = 0;
};

/// Builds the forest: in each connected group, the root maximizes radius minus distance to the
/// group's centre (the spheres' centres weighted by radius) among the spheres that hold no
/// protrusion's tip, or, where every sphere holds one, among those with the most neighbours
/// (where the limbs meet) and of them those whose tip is least prominent (so a big head or a foot
/// is never the body); the tree is the minimum spanning tree by centre
/// distance (so chains follow limbs); joints are numbered breadth-first, the largest group first.
/// Deterministic.
Skeleton build_skeleton(const SphereMesh& spheres);

}  // namespace posable::rigging
