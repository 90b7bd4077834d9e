#pragma once
// What each vertex takes its heat from (H = 1/d² toward the bones it sees), and which vertices
// that see none are reached along the surface from those that do.

#include <array>
#include <vector>

#include <Eigen/Core>

namespace posable::rigging {

// The bones a vertex takes its heat from: up to 4 tied for nearest, or the two ends of the bone
// segment it sees, each with its share of the vertex.
struct NearestBones {
  std::array<int, 4> bone{};
  std::array<double, 4> share{};
  int count = 0;
  double distance = 0.0;  // to the point it takes its heat from
  bool seen = false;      // false: nothing visible, bone[0] is the nearest one
  bool reached = false;   // not seen, but a seen vertex is reached along the surface: no heat
};

/// Marks `reached` every vertex that sees no bone but whose surface leads (along the edges of
/// `triangles`, through other such vertices) to one that sees a bone. A toe behind its neighbour,
/// the inside of a mouth or a claw curled under a hand sees no joint in a straight line, yet
/// belongs to the bones its own surface leads to, not to whatever bone is nearest through the air:
/// such a vertex takes no heat of its own (H = 0), so its weights are the smooth blend the heat
/// equation carries in from the seen vertices around it. A part where nothing sees a bone keeps
/// its nearest bone. Returns how many vertices were reached.
int reach_along_surface(const Eigen::MatrixX3i& triangles, std::vector<NearestBones>& nearest);

}  // namespace posable::rigging
