#pragma once
// Reading model files into a scene::Model: glTF 2.0 (.gltf, .glb) through tinygltf, and OBJ, PLY,
// OFF and STL through OpenMesh. The result is static: an existing skin, morph targets and
// animations are dropped, because Posable rigs every model afresh. Thread-safe: any thread may
// call load_model, also concurrently (OpenMesh's shared readers are used one call at a time).

#include <string>
#include <vector>

#include <scene/model.h>

namespace posable::scene {

/// What load_model produced: a model, or an error a person can act on (it names the file and the
/// problem). `warnings` lists what was read but left out (point and line primitives, a dropped
/// skin or animation, an image that could not be decoded).
struct LoadResult {
  Model model;
  std::string error;
  std::vector<std::string> warnings;
  [[nodiscard]] bool ok() const { return error.empty(); }
};

/// Reads the model at `path`. The format comes from the content where it can (the GLB magic, a
/// JSON object), otherwise from the extension, case-insensitively: .gltf, .glb, .obj, .ply, .off,
/// .stl.
///
/// glTF: every triangle primitive (triangle strips and fans become lists) of the default scene, or
/// of scene 0, or of every root node when the file has no scenes, with the node transforms applied
/// to positions and normals, so all meshes share the model's own coordinate frame. One
/// scene::Mesh per drawn primitive (a mesh used by two nodes appears twice). Materials, textures,
/// samplers and images are kept; images keep their encoded bytes and are decoded to RGBA8. Image
/// and buffer URIs must stay inside the model's folder (data: URIs are fine); nothing outside it is
/// opened.
///
/// OBJ, PLY, OFF, STL: one mesh, polygons triangulated as fans, with normals, texture coordinates
/// and colours where the file has them.
///
/// Fails (never crashes or hangs) on a file that can't be read, is empty or truncated, has bad
/// JSON, claims more data than it holds, holds no triangles, has NaN or infinite coordinates, or
/// indices out of range.
LoadResult load_model(const std::string& path);

}  // namespace posable::scene
