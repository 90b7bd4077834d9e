#pragma once
// Sphere centres that the collapse left outside the shape (the sphere of a curled limb sits in
// the hollow of its curl, that of a thin foot below its sole) moved inside, where a joint must be:
// a bone outside sees no vertex from inside, and a limb turned about it swings about a point in
// the air.

#include <vector>

#include <rigging/sphere_mesh.h>

#include "ray_scene.h"

namespace posable::rigging {

/// Moves each sphere of `spheres` whose centre lies in no shell of `rays` to the medial point
/// (CollapseHistory::medial) of its own patch that is nearest to it, where that point is inside;
/// radii stay. Spheres whose patch holds open surface or spans several parts (`part_of`, welded
/// vertex -> part), and centres the rays cannot decide, stay where they are. A sphere's new centre
/// depends only on its patch, so growing the count by one moves only the spheres of the split.
/// Returns how many moved.
int move_centres_inside(SphereMesh& spheres, const CollapseHistory& history,
                        const std::vector<int>& part_of, const RayScene& rays);

}  // namespace posable::rigging
