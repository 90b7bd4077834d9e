#pragma once
// How far apart the bones lie: what bounds the reach of their heat (HeatOptions::reach).

#include <vector>

#include <rigging/sphere_quadric.h>

namespace posable::rigging {

/// For every bone, the distance from its centre to the nearest other bone's centre (infinity for
/// a lone bone). Exact, in O(b log b) for bones spread through space (a sweep along x).
std::vector<double> bone_spacing(const std::vector<Sphere>& bones);

}  // namespace posable::rigging
