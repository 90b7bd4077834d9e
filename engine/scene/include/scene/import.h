#pragma once
// Reading model files into a scene::Model: glTF 2.0 (.gltf, .glb) through tinygltf, and OBJ, PLY,
// OFF and STL through Posable's own readers. The result is static: an existing skin, morph
// targets and animations are dropped, because Posable rigs every model afresh. Thread-safe: any
// thread may call load_model, also concurrently (the readers share no state).

#include <scene/model.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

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

/// The most a model may hold. A file that would exceed a limit is refused with a message saying
/// so, before its data is allocated. The defaults are the budget of a phone (see the README's
/// "Limits"); tests and fuzzing pass smaller ones.
struct ImportLimits {
  std::uint64_t max_file_bytes = std::uint64_t{1} << 30;
  std::size_t max_vertices = 1'000'000;                         // of the whole model, after reading
  std::size_t max_triangles = 1'000'000;                        // of the whole model
  std::uint64_t max_image_pixels = std::uint64_t{8192} * 8192;  // of one decoded image
  std::uint64_t max_texture_pixels = std::uint64_t{8192} * 8192;  // of all images together
  std::uint64_t max_json_bytes = std::uint64_t{16} << 20;         // a glTF's JSON text
};

/// Which of a glTF file's images load_model decodes to RGBA8 (what a renderer uploads); the rest
/// keep their encoded bytes only (export writes those unchanged) and are checked by their header
/// alone (format, size and the limits).
/// - decoded: every image.
/// - base_color: those a material's base colour texture shows, all that Posable's renderer draws.
///   A PBR model's normal, metallic-roughness and occlusion maps are often as large as its base
///   colour, and decoding them would triple the wait and the memory for pixels nothing draws.
/// - encoded: none, for a program that writes the model again without drawing it.
enum class Images { decoded, base_color, encoded };

/// Reads the model at `path`. The format comes from the content where it can (the GLB magic, a
/// JSON object), otherwise from the extension, case-insensitively: .gltf, .glb, .obj, .ply, .off,
/// .stl.
///
/// glTF: every triangle primitive (triangle strips and fans become lists) of the default scene, or
/// of scene 0, or of every root node when the file has no scenes, with the node transforms applied
/// to positions and normals, so all meshes share the model's own coordinate frame. One
/// scene::Mesh per drawn primitive (a mesh used by two nodes appears twice). Materials, textures,
/// samplers and images are kept; images keep their encoded bytes and, unless `images` says
/// otherwise, are decoded to RGBA8 (Image::rgba; its size is set either way). Image
/// and buffer URIs must stay inside the model's folder (data: URIs are fine); nothing outside it is
/// opened. Extensions: quantized attributes (KHR_mesh_quantization) are read; meshes stored only
/// with Draco or meshopt compression are refused with a message naming the extension; textures
/// in formats stb_image can't decode (KTX2/Basis, WebP) are left out with a warning.
///
/// OBJ, PLY, OFF, STL: one mesh, polygons triangulated as fans, with normals, texture coordinates
/// and colours where the file has them, and one vertex per distinct (file vertex, texture
/// coordinate, normal) that a face uses. PLY may be ASCII or binary of either byte order, with
/// any element and property types; its faces come from `face` and `tristrips` elements. STL is
/// told binary or ASCII by its content, and its corners at one position become one vertex. An
/// OBJ's material library is not opened.
///
/// Fails (never crashes or hangs) on a file that can't be read, is empty or truncated, has bad
/// JSON, claims more data than it holds or than `limits` allow, holds no triangles, has NaN or
/// infinite coordinates, or indices out of range.
LoadResult load_model(const std::string& path, const ImportLimits& limits = {},
                      Images images = Images::decoded);

/// Decodes the images of a model read with Images::encoded that a material's base colour
/// texture shows, as Images::base_color would have: a program that wants to rig sooner reads the
/// model encoded and decodes what it draws beside the rig. Images with pixels already are left
/// as they are. Returns a warning for each image that does not decode after all (its header was
/// sound); its pixels stay empty, so it is drawn without its texture.
std::vector<std::string> decode_base_color_images(Model& model);
/// Whether decode_base_color_images() has anything to decode in `model`.
bool has_base_color_to_decode(const Model& model);

}  // namespace posable::scene
