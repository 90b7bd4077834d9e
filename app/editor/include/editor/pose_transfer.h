#pragma once
// Keeping a pose across a change of rig, and baking a pose into the mesh. Thread-safe: pure
// functions over plain data.
//
// Changing the handle count re-rigs the same rest mesh from the model's one ModelRigger, so both
// rigs skin the same vertices. The new pose is fitted to the old posed surface: every new joint
// gets the rigid transform (Kabsch, weighted by the joint's skin weights) that best carries its
// vertices from rest to where the old rig put them; locals follow from those globals. Rigid parts
// come across exactly; bends land within the blend of the coarser rig.

#include <string>

#include <scene/model.h>
#include <scene/pose.h>

namespace posable::editor {

/// Posed positions of every mesh of a rigged model (linear blend skinning by `pose`), as one
/// array in the order of Model::meshes. Precondition: `model` is rigged and `pose` matches it.
std::vector<glm::vec3> posed_positions(const scene::Model& model, const scene::Pose& pose);

/// A pose for the rig of `to` that reproduces `target` (one position per vertex of `to`, as
/// posed_positions gives), fitted joint by joint. A joint with no weighted vertices keeps its
/// parent's motion. Precondition: `to` is rigged; target.size() == to.vertex_count().
scene::Pose fit_pose(const scene::Model& to, const std::vector<glm::vec3>& target);

/// The model with `pose` baked into its meshes (positions and normals skinned on the CPU) and no
/// skin or skeleton left: a static model whose rest shape is the posed shape.
/// Precondition: `model` is rigged and `pose` matches it.
scene::Model bake_pose(const scene::Model& model, const scene::Pose& pose);

}  // namespace posable::editor
