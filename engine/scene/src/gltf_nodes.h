#pragma once
// The node walk of a parsed, checked glTF file: world matrices (a tree, no cycles), the drawn
// nodes of the default scene, and each triangle primitive as a scene::Mesh in model
// coordinates (skinned ones at the pose the file's nodes describe).

#include <string>

#include <scene/import.h>
#include <tiny_gltf.h>

#include "gltf_images.h"

namespace posable::scene::detail {

/// Fills `out.model` from `m` (images, moved out of `stash`, and materials), within `limits`;
/// warnings for what is left out go to `out.warnings`. Returns the problem, or empty.
std::string convert_gltf(const tinygltf::Model& m, ImageStash& stash, const ImportLimits& limits,
                         LoadResult& out);

}  // namespace posable::scene::detail
