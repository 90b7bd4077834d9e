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

/// The problem with a glTF JSON text, or empty.
std::string check_json(const char* text, std::size_t size);

}  // namespace posable::scene::detail
