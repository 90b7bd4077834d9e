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
/// to every input vertex through `welded_of`. Stray islands are cut: a joint's region (where it
/// keeps weight) falls into pieces joined along `triangles` (the welded mesh's); in each part of
/// the mesh (`part_of`, welded vertex -> part) it keeps the pieces where it is the largest weight
/// at some vertex (its own territory, which may lie on both faces of a thin slab), or where it is
/// nowhere the largest, its piece with the largest weight, and drops the rest, so that a joint
/// moves no patch away from its bone. Records in `stats` what the limit cost and, apart, what the
/// cut took (the weights the heat solve gives are all but sparse enough, HeatOptions::reach).
/// Weight columns are joint indices (at most 65536 joints); the matrix is taken by value and
/// freed once read, so a caller done with it moves it in. Deterministic: the same skin and stats
/// on any number of `threads` (the calling thread and up to threads - 1 of its own).
Skin limited_skin(WeightMatrix weights, const Eigen::MatrixX3i& triangles,
                  const std::vector<int>& part_of, const std::vector<int>& welded_of,
                  WeightStats& stats, int threads = 1);

/// limited_skin() with the edges of the welded mesh's triangles given (unique_edges()), so that a
/// caller skinning the same mesh again and again finds them once.
Skin limited_skin(WeightMatrix weights, const std::vector<std::array<int, 2>>& edges,
                  const std::vector<int>& part_of, const std::vector<int>& welded_of,
                  WeightStats& stats, int threads = 1);

/// The welded mesh's edges as limited_skin() goes over them: each once (unique_edges()), and
/// each vertex's place in a breadth-first search along them, by which the work is split among
/// threads (into balls on the surface, with few edges between them).
struct SkinEdges {
  std::vector<std::array<int, 2>> edges;
  std::vector<int> search_place;  // per vertex
};

/// The SkinEdges of a mesh of `vertices` vertices and these triangles.
SkinEdges skin_edges(const Eigen::MatrixX3i& triangles, int vertices);

/// The SkinEdges of a mesh of `vertices` vertices whose edges are known (as unique_edges() gives
/// them, PreparedMesh::edges).
SkinEdges skin_edges(std::vector<std::array<int, 2>> edges, int vertices);

/// limited_skin() with the SkinEdges of the welded mesh given, so that a caller skinning the same
/// mesh again and again finds them once. The same skin and stats as the overloads above.
Skin limited_skin(WeightMatrix weights, const SkinEdges& edges, const std::vector<int>& part_of,
                  const std::vector<int>& welded_of, WeightStats& stats, int threads = 1);

/// Each edge of `triangles` once, as (a, b) with a < b, in ascending order.
std::vector<std::array<int, 2>> unique_edges(const Eigen::MatrixX3i& triangles);

}  // namespace posable::rigging
