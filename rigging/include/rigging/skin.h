#pragma once
// The 4-influence skin that GPUs and glTF take, from full bone weights on the welded mesh.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <rigging/heat_weights.h>
#include <rigging/report.h>

namespace posable::rigging {

struct Skin4 {
  std::vector<std::array<std::uint16_t, 4>> joints;  // per input vertex
  std::vector<std::array<float, 4>> weights;         // largest first, sum 1; unused slots 0
};

/// Keeps the 4 largest weights of every welded vertex, renormalized, and hands them to every
/// input vertex through `welded_of`. Records what the truncation cost in `stats`. Weight columns
/// are joint indices (at most 65536 joints).
Skin4 top_four_skin(const WeightMatrix& weights, const std::vector<int>& welded_of,
                    WeightStats& stats);

}  // namespace posable::rigging
