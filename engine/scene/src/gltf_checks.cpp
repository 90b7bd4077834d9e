#include "gltf_checks.h"

#include <algorithm>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "gltf_sandbox.h"

namespace posable::scene::detail {
namespace {

using nlohmann::json;

constexpr std::size_t max_json_depth = 64;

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

// Checks the JSON before tinygltf sees it: well-formed, not absurdly deep, URIs inside the folder,
// no required extension Posable can't read.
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
      const bool readable = name == "KHR_mesh_quantization" || name == "KHR_texture_transform" ||
                            name.rfind("KHR_materials_", 0) == 0;
      if (!readable)
        return "the file requires the extension " + name + ", which Posable can't read";
    }
  }
  return {};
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
