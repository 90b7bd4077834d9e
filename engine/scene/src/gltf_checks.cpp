#include "gltf_checks.h"

#include <algorithm>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "gltf_sandbox.h"

namespace posable::scene::detail {
namespace {

using nlohmann::json;

constexpr std::size_t max_json_depth = 64;

struct Extension {
  const char* name;
  const char* what;
  const char* advice;  // for a file Posable can't read because of it
};

// Compressed geometry Posable can't decode: with it, the file's meshes can't be read at all.
constexpr Extension geometry_codecs[] = {
    {"KHR_draco_mesh_compression", "Draco mesh compression",
     "export it again without Draco compression"},
    {"EXT_meshopt_compression", "meshoptimizer compression",
     "export it again without meshopt compression"},
    {"KHR_meshopt_compression", "meshoptimizer compression",
     "export it again without meshopt compression"},
};

// Image formats stb_image can't decode: the model loads, those textures are left out.
constexpr Extension texture_codecs[] = {
    {"KHR_texture_basisu", "KTX2 / Basis Universal textures", ""},
    {"EXT_texture_webp", "WebP textures", ""},
    {"EXT_texture_avif", "AVIF textures", ""},
};

// Read as far as Posable needs them (quantized attributes are read like any other).
bool readable(const std::string& name) {
  return name == "KHR_mesh_quantization" || name == "KHR_texture_transform" ||
         name == "KHR_materials_emissive_strength" || name.rfind("KHR_materials_", 0) == 0;
}

const Extension* geometry_codec(const std::string& name) {
  for (const Extension& e : geometry_codecs) {
    if (name == e.name) return &e;
  }
  return nullptr;
}

std::string cannot_read(const Extension& e) {
  return std::string("the file's meshes are stored with the glTF extension ") + e.name + " (" +
         e.what + "), which Posable can't read; " + e.advice;
}

bool has_extension(const json& object, const char* name) {
  if (!object.is_object()) return false;
  const auto ext = object.find("extensions");
  return ext != object.end() && ext->is_object() && ext->contains(name);
}

// Geometry that only a compression extension holds, used but not required (the file then
// claims to have uncompressed fallback data, which it may not): an accessor of a compressed
// primitive without a buffer view, or a meshopt buffer view whose buffer is only a fallback.
std::string compressed_only(const json& doc) {
  const auto accessors = doc.find("accessors");
  const auto meshes = doc.find("meshes");
  if (meshes != doc.end() && meshes->is_array()) {
    for (const json& mesh : *meshes) {
      if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) {
        continue;
      }
      for (const json& prim : mesh["primitives"]) {
        if (!has_extension(prim, "KHR_draco_mesh_compression")) continue;
        const auto attributes = prim.find("attributes");
        if (attributes == prim.end() || !attributes->is_object()) continue;
        const auto position = attributes->find("POSITION");
        if (position == attributes->end() || !position->is_number_unsigned() ||
            accessors == doc.end() || !accessors->is_array()) {
          continue;
        }
        const auto index = position->get<std::size_t>();
        if (index < accessors->size() && !(*accessors)[index].contains("bufferView")) {
          return cannot_read(geometry_codecs[0]);
        }
      }
    }
  }
  const auto views = doc.find("bufferViews");
  const auto buffers = doc.find("buffers");
  if (views == doc.end() || !views->is_array() || buffers == doc.end() || !buffers->is_array()) {
    return {};
  }
  for (const json& view : *views) {
    for (const char* name : {"EXT_meshopt_compression", "KHR_meshopt_compression"}) {
      if (!has_extension(view, name)) continue;
      const auto buffer = view.find("buffer");
      if (buffer == view.end() || !buffer->is_number_unsigned()) continue;
      const auto b = buffer->get<std::size_t>();
      if (b >= buffers->size()) continue;
      const json& target = (*buffers)[b];
      const bool fallback_only = has_extension(target, name) &&
                                 target["extensions"][name].is_object() &&
                                 target["extensions"][name].value("fallback", false);
      if (fallback_only) return cannot_read(*geometry_codec(name));
    }
  }
  return {};
}

// Nesting depth of a JSON text, counted outside strings; tinygltf parses extras recursively.
std::size_t json_depth(const char* text, std::size_t size) {
  std::size_t depth = 0;
  std::size_t deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == '}' || c == ']') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

std::uint32_t read_u32(const Bytes& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

}  // namespace

std::string check_json(const char* text, std::size_t size) {
  if (json_depth(text, size) > max_json_depth) return "the JSON is nested too deeply";
  json doc = json::parse(text, text + size, nullptr, false);
  if (doc.is_discarded()) {
    // Parse again with exceptions for the position of the error.
    try {
      doc = json::parse(text, text + size);
    } catch (const json::exception& e) {
      return std::string("bad JSON: ") + e.what();
    }
    return "bad JSON";
  }
  if (!doc.is_object()) return "bad JSON: the top level is not an object";
  for (const char* list : {"images", "buffers"}) {
    const auto it = doc.find(list);
    if (it == doc.end() || !it->is_array()) continue;
    for (std::size_t i = 0; i < it->size(); ++i) {
      const json& item = (*it)[i];
      if (!item.is_object()) continue;
      const auto length = item.find("byteLength");
      if (length != item.end() && length->is_number() &&
          length->get<double>() > static_cast<double>(std::uint64_t{1} << 30)) {
        return std::string(list) + "[" + std::to_string(i) + "] claims " + length->dump() +
               " bytes, more than any file Posable reads";
      }
      const auto uri = item.find("uri");
      if (uri == item.end() || !uri->is_string()) continue;
      const std::string problem = uri_problem(uri->get<std::string>());
      if (!problem.empty()) {
        std::string shown = uri->get<std::string>().substr(0, 80);
        return std::string(list) + "[" + std::to_string(i) + "] uri '" + shown + "' " + problem;
      }
    }
  }
  const auto required = doc.find("extensionsRequired");
  if (required != doc.end() && required->is_array()) {
    for (const json& e : *required) {
      if (!e.is_string()) continue;
      const std::string name = e.get<std::string>();
      if (const Extension* codec = geometry_codec(name)) return cannot_read(*codec);
      bool texture_codec = false;
      for (const Extension& t : texture_codecs) texture_codec |= name == t.name;
      if (!readable(name) && !texture_codec) {
        return "the file needs the glTF extension " + name + ", which Posable can't read";
      }
    }
  }
  return compressed_only(doc);
}

std::string describe_extension(const std::string& name) {
  for (const Extension& e : geometry_codecs) {
    if (name == e.name) return name + " (" + e.what + ")";
  }
  for (const Extension& e : texture_codecs) {
    if (name == e.name) return name + " (" + e.what + ")";
  }
  return name;
}

bool is_texture_codec(const std::string& name) {
  for (const Extension& e : texture_codecs) {
    if (name == e.name) return true;
  }
  return false;
}

// Validates the GLB container and finds its JSON chunk.
std::string check_glb(const Bytes& b, std::size_t& json_at, std::size_t& json_size) {
  if (b.size() < 20) return "truncated GLB: " + std::to_string(b.size()) + " bytes, no header";
  const std::uint32_t version = read_u32(b, 4);
  if (version != 2) return "GLB version " + std::to_string(version) + " (only 2 is supported)";
  const std::uint64_t length = read_u32(b, 8);
  if (length > b.size()) {
    return "truncated GLB: the header says " + std::to_string(length) + " bytes, the file has " +
           std::to_string(b.size());
  }
  const std::uint64_t chunk = read_u32(b, 12);
  if (read_u32(b, 16) != 0x4E4F534Au) return "bad GLB: the first chunk is not JSON";
  if (chunk == 0 || 20 + chunk > length) {
    return "truncated GLB: the JSON chunk claims " + std::to_string(chunk) +
           " bytes, the file has " + std::to_string(length - 20) + " after the header";
  }
  json_at = 20;
  json_size = static_cast<std::size_t>(chunk);
  std::uint64_t at = 20 + chunk;
  while (at < length) {
    if (at + 8 > length) return "truncated GLB: a chunk header is cut off";
    const std::uint64_t size = read_u32(b, static_cast<std::size_t>(at));
    if (at + 8 + size > length) {
      return "truncated GLB: a chunk claims " + std::to_string(size) + " bytes, the file has " +
             std::to_string(length - at - 8);
    }
    at += 8 + size;
  }
  return {};
}

}  // namespace posable::scene::detail
