#pragma once
// How big a handle is: the one size that drawing and picking share. A handle starts from its
// joint's sphere-mesh sphere, shrunk so that neighbours do not overlap, and is capped at a small
// share of the skeleton's extent, so that the big spheres of a body (the root's, most often) do
// not hide the model; which handle is the root is shown by colour, not by size. On screen the
// renderer keeps a few millimetres at least where handles have room, and picking a 9 mm target
// (posing/handle_pick.h).
// Thread-safe: pure functions over plain data.

#include <vector>

#include <scene/model.h>

namespace posable::scene {

/// Share of a sphere's radius that its handle takes.
inline constexpr float handle_shrink = 0.6f;
/// Largest handle radius, as a share of the skeleton's extent (its joints' spheres' bounding
/// box diagonal).
inline constexpr float handle_cap = 0.035f;

/// One radius per joint, model units.
std::vector<float> handle_radii(const Skeleton& skeleton);

}  // namespace posable::scene
