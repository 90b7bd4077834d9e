#pragma once
// The collapse history over a ray scene the caller already has (Rigger shares one scene between
// the history and the heat solver, so the BVH is built once per model).

#include <rigging/sphere_mesh.h>

#include "ray_scene.h"

namespace posable::rigging {

/// build_collapse_history() with `rays` built over `mesh`; `rays` is only used during the call.
CollapseHistory build_collapse_history(const PreparedMesh& mesh, const RayScene& rays,
                                       const SphereMeshOptions& options, const Progress& progress);

}  // namespace posable::rigging
