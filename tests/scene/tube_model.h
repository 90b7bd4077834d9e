#pragma once
// A skinned test model built in code, shared by the scene tests (CPU skinning) and the render
// tests (GPU skinning, golden images): a tube with a 3-joint chain skin and a pose that bends it.

#include <scene/model.h>
#include <scene/pose.h>

namespace posable::scene::testing {

/// A tube of `rings` x `segments` vertices along +Y from 0 to 2 (radius 0.3) with a smooth
/// 3-joint chain skin (joints at y = 0, 1, 2), normals, UVs, vertex colours and an 8x8 checker
/// texture.
Model make_tube_model(int rings = 24, int segments = 24);

/// A pose of the tube's skeleton: the root moved and turned, the middle joint bent by
/// `bend_degrees` about Z, the tip twisted about its own axis.
Pose bent_pose(const Skeleton& skeleton, float bend_degrees = 70.0f);

}  // namespace posable::scene::testing
