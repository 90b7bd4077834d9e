#pragma once
// The skin that GPUs and glTF take (up to 8 influences per vertex, glTF's JOINTS_0/WEIGHTS_0 and
// JOINTS_1/WEIGHTS_1), from full bone weights on the welded mesh.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <rigging/heat_weights.h>
#include <rigging/report.h>

namespace posable::rigging {

/// Influences per vertex: two sets of 4, as glTF, the renderer and the CPU skinning carry them.
constexpr int max_influences = 8;

using SkinJoints = std::array<std::uint16_t, max_influences>;
using SkinWeights = std::array<float, max_influences>;

struct Skin {
  std::vector<SkinJoints> joints;    // per input vertex
  std::vector<SkinWeights> weights;  // largest first, sum 1; unused slots 0 with joint 0
};

/// Keeps the max_influences largest weights of every welded vertex, renormalized, and hands them
/// to every input vertex through `welded_of`. Islands are cut: where a joint's weight ranks among
/// a vertex's largest only in a piece (joined along `triangles`, the welded mesh's) whose largest
/// weight for it is under a twentieth of its largest in that part of the mesh (`part_of`, welded
/// vertex -> part), the piece is dropped, so a joint's region does not scatter. Records what the
/// limit cost in `stats` (the weights the heat solve gives are all but sparse enough,
/// HeatOptions::reach). Weight columns are joint indices (at most 65536 joints); the matrix is
/// taken by value and freed once read, so a caller done with it moves it in. Deterministic:
/// the same skin and stats on any number of `threads` (the calling thread and up to threads - 1
/// of its own).
Skin limited_skin(WeightMatrix weights, const Eigen::MatrixX3i& triangles,
                  const std::vector<int>& part_of, const std::vector<int>& welded_of,
                  WeightStats& stats, int threads = 1);

/// limited_skin() with the edges of the welded mesh's triangles given (unique_edges()), so that a
/// caller skinning the same mesh again and again finds them once.
Skin limited_skin(WeightMatrix weights, const std::vector<std::array<int, 2>>& edges,
                  const std::vector<int>& part_of, const std::vector<int>& welded_of,
                  WeightStats& stats, int threads = 1);

/// Each edge of `triangles` once, as (a, b) with a < b, in ascending order.
std::vector<std::array<int, 2>> unique_edges(const Eigen::MatrixX3i& triangles);

}  // namespace posable::rigging
