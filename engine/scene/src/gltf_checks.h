#pragma once
// Checks on a glTF file before tinygltf parses it: the GLB container's chunks, and the JSON's
// shape (well-formed, not absurdly deep, URIs inside the folder, no required extension Posable
// can't read, no geometry only an unreadable extension holds).

#include <cstddef>
#include <string>

#include "import_formats.h"

namespace posable::scene::detail {

/// The problem with a GLB container, or empty; sets where its JSON chunk is.
std::string check_glb(const Bytes& bytes, std::size_t& json_at, std::size_t& json_size);

/// The problem with a glTF JSON text, or empty: bad or too deeply nested JSON, a URI that leaves
/// the folder, a required extension Posable can't read, or meshes stored only in a compression
/// extension (Draco, meshopt), named with what it is and what to do.
std::string check_json(const char* text, std::size_t size);

/// An extension's name with what it is, for messages ("KHR_texture_basisu (KTX2 / Basis
/// Universal textures)"); the bare name for others.
std::string describe_extension(const std::string& name);

/// Whether the extension stores images in a format Posable can't decode (the model loads without
/// those textures).
bool is_texture_codec(const std::string& name);

}  // namespace posable::scene::detail
