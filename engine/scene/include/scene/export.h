#pragma once
// Writing a scene::Model as binary glTF 2.0 (GLB), with its skin when it is rigged. Thread-safe:
// each call works on its own data.

#include <string>

#include <base/result.h>
#include <scene/model.h>
#include <scene/pose.h>

namespace posable::scene {

using posable::Status;

struct ExportOptions {
  /// When set, the joint nodes carry this pose's local transforms (the posed model); otherwise the
  /// rest pose. Must have one transform per joint of the model's skeleton.
  const Pose* pose = nullptr;
  /// Writes each joint's handle radius (Joint::radius, model units) as the joint node's
  /// extras {"posable_radius": r}, so that a rigged file can be posed again with its handles.
  bool write_handle_extras = true;
  /// Name written as asset.generator.
  std::string generator = "Posable";
};

/// Writes `model` to `path` as GLB, through the atomic writer (base/atomic_file.h).
///
/// Layout: one buffer; one glTF mesh with one primitive per scene::Mesh (meshes without triangles
/// are left out), each drawn by its own root node with no transform, so positions stay in model
/// coordinates. Attributes POSITION (with min/max), NORMAL, TEXCOORD_0 and COLOR_0 as floats where
/// the mesh has them, and TANGENT (from the UVs) where its material has a normal texture; indices
/// in the smallest unsigned type that fits. Materials, textures,
/// samplers and images (embedded in the buffer with their MIME type) follow the model's.
///
/// A rigged model (non-empty skeleton; every mesh then has joints and weights) also gets one node
/// per joint, named, parented as in the skeleton, with local translation rest_position minus the
/// parent's rest_position (or the pose's transforms); one skin listing the joints, with inverse
/// bind matrices that translate by -rest_position; JOINTS_0 (unsigned byte below 256 joints, else
/// unsigned short) and WEIGHTS_0 (float, renormalized to sum 1; unused slots are joint 0 with
/// weight 0), and JOINTS_1/WEIGHTS_1 alike where a mesh has a second set of 4 influences that
/// some vertex uses (the 8 then sum to 1). skin.skeleton is the root joint when there is one; a
/// forest of several roots hangs under one extra node, "skeleton", which is then skin.skeleton.
///
/// The failure's message names the file and the problem.
Status save_glb(const Model& model, const std::string& path, const ExportOptions& options = {});

}  // namespace posable::scene
