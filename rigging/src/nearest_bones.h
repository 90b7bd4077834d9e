#pragma once
// What each vertex takes its heat from (H = 1/d² toward the bones it sees), and the way a
// vertex that sees none finds one along the surface.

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
  bool reached = false;   // not seen, but took the bones of a seen vertex along the surface
};

/// Gives every vertex that sees no bone the bones of the seen vertex nearest to it along the
/// mesh's edges (those of `triangles`), at the distance of that
/// vertex's bones plus the way there, and marks it `reached`. A toe behind its neighbour, a jaw
/// behind the teeth, or a claw curled under a hand sees no joint in a straight line, yet belongs
/// to the bones its own surface leads to, not to whatever bone is nearest through the air. A part
/// of the mesh where nothing sees a bone keeps the nearest bone. Serial and deterministic.
/// Returns how many vertices were reached.
int reach_along_surface(const Eigen::MatrixX3d& v, const Eigen::MatrixX3i& triangles,
                        std::vector<NearestBones>& nearest);

}  // namespace posable::rigging
