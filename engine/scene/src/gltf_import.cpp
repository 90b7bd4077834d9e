// glTF 2.0 import. tinygltf parses; everything it hands over is checked here before use, because
// tinygltf trusts accessor ranges and would let a hostile file read outside its buffers. File
// access goes through callbacks that open nothing outside the model's folder.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <stb_image.h>
#include <tiny_gltf.h>

#include "import_formats.h"

namespace posable::scene::detail {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t max_json_depth = 64;
// An accessor without a bufferView is all zeros (plus sparse values); its count is bounded by
// this, since no buffer bounds it.
constexpr std::uint64_t max_unbacked_count = std::uint64_t{1} << 24;

std::string decode_percent(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// Why a relative URI may not be used, or empty when it stays inside the model's folder.
std::string uri_problem(const std::string& raw) {
  if (raw.rfind("data:", 0) == 0) return {};
  const std::string uri = decode_percent(raw);
  if (uri.empty()) return "is empty";
  if (uri.find('\0') != std::string::npos) return "contains a NUL character";
  if (uri.find("://") != std::string::npos || uri.rfind("file:", 0) == 0) {
    return "is not a relative path (only files beside the model and data: URIs are read)";
  }
  if (uri[0] == '/' || uri[0] == '\\' || (uri.size() > 1 && uri[1] == ':')) {
    return "is an absolute path (only files beside the model are read)";
  }
  std::size_t start = 0;
  while (start <= uri.size()) {
    std::size_t end = uri.find_first_of("/\\", start);
    if (end == std::string::npos) end = uri.size();
    if (uri.compare(start, end - start, "..") == 0) return "leaves the model's folder (\"..\")";
    start = end + 1;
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

std::uint32_t read_u32(const Bytes& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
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

// File access for tinygltf, confined to one folder.
struct Sandbox {
  fs::path root;  // canonical
  std::string violation;
};

std::optional<fs::path> inside(const Sandbox& box, const std::string& path) {
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(fs::path(path), ec);
  if (ec) return std::nullopt;
  const auto mismatch =
      std::mismatch(box.root.begin(), box.root.end(), resolved.begin(), resolved.end());
  if (mismatch.first != box.root.end()) return std::nullopt;
  return resolved;
}

bool sandbox_exists(const std::string& path, void* user) {
  auto* box = static_cast<Sandbox*>(user);
  const auto resolved = inside(*box, path);
  std::error_code ec;
  if (!resolved) {
    if (box->violation.empty()) box->violation = path;
    return false;
  }
  return fs::is_regular_file(*resolved, ec);
}

std::string sandbox_expand(const std::string& path, void*) { return path; }

bool sandbox_read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                  void* user) {
  auto* box = static_cast<Sandbox*>(user);
  const auto resolved = inside(*box, path);
  if (!resolved) {
    if (box->violation.empty()) box->violation = path;
    if (err) *err += "refused to read outside the model's folder: " + path + "\n";
    return false;
  }
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(*resolved, ec);
  if (ec || size > (std::uintmax_t{1} << 30)) {
    if (err) *err += "can't read " + path + "\n";
    return false;
  }
  std::ifstream in(*resolved, std::ios::binary);
  out->resize(static_cast<std::size_t>(size));
  if (!in || (size > 0 &&
              !in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size)))) {
    if (err) *err += "can't read " + path + "\n";
    return false;
  }
  return true;
}

bool sandbox_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not allowed while importing\n";
  return false;
}

// Keeps each image's encoded bytes and decodes it to RGBA8, refusing absurd sizes.
struct ImageStash {
  const ImportLimits& limits;
  std::map<int, Bytes> encoded;
  std::vector<std::string> warnings;
  std::uint64_t pixels = 0;  // decoded so far
};

bool decode_image(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                  const unsigned char* bytes, int size, void* user) {
  auto* stash = static_cast<ImageStash*>(user);
  if (size <= 0) return true;
  stash->encoded[index].assign(bytes, bytes + size);
  int w = 0;
  int h = 0;
  int c = 0;
  const std::string label = "image " + std::to_string(index) + " ('" + image->name + "')";
  if (!stbi_info_from_memory(bytes, size, &w, &h, &c) || w <= 0 || h <= 0) {
    stash->warnings.push_back(label + " can't be decoded; its texture is left out");
    return true;
  }
  const std::uint64_t area = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
  if (area > stash->limits.max_image_pixels) {
    stash->warnings.push_back(label + " has " + std::to_string(w) + " x " + std::to_string(h) +
                              " pixels, more than the " +
                              std::to_string(stash->limits.max_image_pixels) +
                              " Posable decodes; its texture is left out");
    return true;
  }
  if (stash->pixels + area > stash->limits.max_texture_pixels) {
    stash->warnings.push_back(label + " would take the textures past " +
                              std::to_string(stash->limits.max_texture_pixels) +
                              " pixels in all, the most Posable decodes; its texture is left out");
    return true;
  }
  stash->pixels += area;
  unsigned char* pixels = stbi_load_from_memory(bytes, size, &w, &h, &c, 4);
  if (!pixels) {
    stash->warnings.push_back(label + " can't be decoded (" + std::string(stbi_failure_reason()) +
                              "); its texture is left out");
    return true;
  }
  image->width = w;
  image->height = h;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image.assign(pixels,
                      pixels + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(pixels);
  return true;
}

// A checked view of an accessor's elements.
struct AccessorView {
  const std::uint8_t* base = nullptr;  // null: all zeros before sparse values
  std::size_t stride = 0;
  std::size_t count = 0;
  int components = 0;
  int component_type = 0;
  bool normalized = false;
};

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

double component_value(const std::uint8_t* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// Checks that [offset, offset + size) lies in a buffer view, and the view in its buffer; returns
// the view's first byte.
std::string view_range(const tinygltf::Model& m, int view_index, std::uint64_t offset,
                       std::uint64_t size, const std::uint8_t*& begin, std::uint64_t& view_length,
                       std::uint64_t& view_stride) {
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= m.bufferViews.size()) {
    return "refers to bufferView " + std::to_string(view_index) + ", which does not exist";
  }
  const tinygltf::BufferView& view = m.bufferViews[static_cast<std::size_t>(view_index)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size()) {
    return "uses bufferView " + std::to_string(view_index) + " of a buffer that does not exist";
  }
  const std::vector<unsigned char>& data = m.buffers[static_cast<std::size_t>(view.buffer)].data;
  const std::uint64_t vo = view.byteOffset;
  const std::uint64_t vl = view.byteLength;
  if (vo > data.size() || vl > data.size() - vo) {
    return "uses bufferView " + std::to_string(view_index) + ", which claims " +
           std::to_string(vl) + " bytes at " + std::to_string(vo) + " of a buffer of " +
           std::to_string(data.size());
  }
  if (offset > vl || size > vl - offset) {
    return "claims more data than bufferView " + std::to_string(view_index) + " holds (" +
           std::to_string(offset) + " + " + std::to_string(size) + " > " + std::to_string(vl) +
           " bytes)";
  }
  begin = data.data() + vo;
  view_length = vl;
  view_stride = view.byteStride;
  return {};
}

std::string check_accessor(const tinygltf::Model& m, int index, AccessorView& out) {
  if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size()) {
    return "accessor " + std::to_string(index) + " does not exist";
  }
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
  const std::string label = "accessor " + std::to_string(index);
  const int csize = component_size(a.componentType);
  const int comps = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  if (csize == 0 || comps <= 0 || comps > 4) {
    return label + " has an unsupported component type or element type";
  }
  out.components = comps;
  out.component_type = a.componentType;
  out.normalized = a.normalized;
  out.count = a.count;
  const std::uint64_t element =
      static_cast<std::uint64_t>(csize) * static_cast<std::uint64_t>(comps);
  if (a.bufferView >= 0) {
    const std::uint8_t* begin = nullptr;
    std::uint64_t length = 0;
    std::uint64_t stride = 0;
    std::string problem = view_range(m, a.bufferView, a.byteOffset, 0, begin, length, stride);
    if (!problem.empty()) return label + " " + problem;
    if (stride == 0) stride = element;
    if (stride < element) return label + " has a byteStride smaller than its element";
    if (a.count > 0) {
      const std::uint64_t room = length - a.byteOffset;
      if (room < element || (a.count - 1) > (room - element) / stride) {
        return label + " claims " + std::to_string(a.count) +
               " elements, more than its bufferView holds (" + std::to_string(length) + " bytes)";
      }
    }
    out.base = begin + a.byteOffset;
    out.stride = static_cast<std::size_t>(stride);
  } else if (a.count > max_unbacked_count) {
    return label + " claims " + std::to_string(a.count) + " elements with no data behind them";
  }
  if (a.sparse.isSparse) {
    if (a.sparse.count < 0 || static_cast<std::uint64_t>(a.sparse.count) > a.count) {
      return label + " has a sparse count larger than its count";
    }
    if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0) {
      return label + " has a negative sparse byteOffset";
    }
    const int isize = component_size(a.sparse.indices.componentType);
    if (isize == 0 || a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT) {
      return label + " has sparse indices of an invalid type";
    }
    const std::uint8_t* begin = nullptr;
    std::uint64_t length = 0;
    std::uint64_t stride = 0;
    const auto n = static_cast<std::uint64_t>(a.sparse.count);
    std::string problem = view_range(m, a.sparse.indices.bufferView,
                                     static_cast<std::uint64_t>(a.sparse.indices.byteOffset),
                                     n * static_cast<std::uint64_t>(isize), begin, length, stride);
    if (problem.empty()) {
      problem = view_range(m, a.sparse.values.bufferView,
                           static_cast<std::uint64_t>(a.sparse.values.byteOffset), n * element,
                           begin, length, stride);
    }
    if (!problem.empty()) return label + " (sparse) " + problem;
  }
  return {};
}

// Reads a checked accessor as doubles, `components` per element, sparse values applied.
std::string read_accessor(const tinygltf::Model& m, int index, std::vector<double>& values,
                          int& components) {
  AccessorView v;
  std::string problem = check_accessor(m, index, v);
  if (!problem.empty()) return problem;
  components = v.components;
  const int csize = component_size(v.component_type);
  values.assign(v.count * static_cast<std::size_t>(v.components), 0.0);
  if (v.base) {
    for (std::size_t e = 0; e < v.count; ++e) {
      const std::uint8_t* p = v.base + e * v.stride;
      for (int c = 0; c < v.components; ++c) {
        values[e * static_cast<std::size_t>(v.components) + static_cast<std::size_t>(c)] =
            component_value(p + c * csize, v.component_type, v.normalized);
      }
    }
  }
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
  if (a.sparse.isSparse && a.sparse.count > 0) {
    const auto& iv = m.bufferViews[static_cast<std::size_t>(a.sparse.indices.bufferView)];
    const auto& vv = m.bufferViews[static_cast<std::size_t>(a.sparse.values.bufferView)];
    const std::uint8_t* ip = m.buffers[static_cast<std::size_t>(iv.buffer)].data.data() +
                             iv.byteOffset + static_cast<std::size_t>(a.sparse.indices.byteOffset);
    const std::uint8_t* vp = m.buffers[static_cast<std::size_t>(vv.buffer)].data.data() +
                             vv.byteOffset + static_cast<std::size_t>(a.sparse.values.byteOffset);
    const int isize = component_size(a.sparse.indices.componentType);
    for (std::size_t s = 0; s < static_cast<std::size_t>(a.sparse.count); ++s) {
      const auto target = static_cast<std::size_t>(component_value(
          ip + s * static_cast<std::size_t>(isize), a.sparse.indices.componentType, false));
      if (target >= v.count) {
        return "accessor " + std::to_string(index) + " has a sparse index out of range";
      }
      for (int c = 0; c < v.components; ++c) {
        values[target * static_cast<std::size_t>(v.components) + static_cast<std::size_t>(c)] =
            component_value(
                vp + (s * static_cast<std::size_t>(v.components) + static_cast<std::size_t>(c)) *
                         static_cast<std::size_t>(csize),
                v.component_type, v.normalized);
      }
    }
  }
  return {};
}

glm::dmat4 local_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
  glm::dmat4 t(1.0);
  if (node.translation.size() == 3) {
    t = glm::translate(t,
                       glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (node.rotation.size() == 4) {
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double len = glm::length(q);
    if (len > 0.0 && std::isfinite(len)) t *= glm::mat4_cast(q / len);
  }
  if (node.scale.size() == 3) {
    t = glm::scale(t, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  }
  return t;
}

// Turns a primitive's index stream into a triangle list.
std::vector<std::uint32_t> triangle_list(const std::vector<std::uint32_t>& idx, int mode) {
  std::vector<std::uint32_t> out;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    out.assign(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(idx.size() / 3 * 3));
  } else if (idx.size() >= 3) {
    out.reserve((idx.size() - 2) * 3);
    for (std::size_t i = 0; i + 2 < idx.size(); ++i) {
      std::uint32_t a = 0;
      std::uint32_t b = 0;
      std::uint32_t c = 0;
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        a = idx[i + (i % 2)];
        b = idx[i + 1 - (i % 2)];
        c = idx[i + 2];
      } else {
        a = idx[0];
        b = idx[i + 1];
        c = idx[i + 2];
      }
      if (a == b || b == c || a == c) continue;
      out.insert(out.end(), {a, b, c});
    }
  }
  return out;
}

class Converter {
 public:
  Converter(const tinygltf::Model& m, const ImageStash& stash, const ImportLimits& limits,
            LoadResult& out)
      : m_(m), stash_(stash), limits_(limits), out_(out) {}

  std::string run() {
    copy_images_and_materials();
    std::string problem = compute_world_matrices();
    if (!problem.empty()) return problem;
    std::vector<int> roots;
    int scene = m_.defaultScene;
    if (scene < 0 || static_cast<std::size_t>(scene) >= m_.scenes.size())
      scene = m_.scenes.empty() ? -1 : 0;
    if (scene >= 0) {
      roots = m_.scenes[static_cast<std::size_t>(scene)].nodes;
    } else {
      for (std::size_t n = 0; n < m_.nodes.size(); ++n) {
        if (parent_[n] < 0) roots.push_back(static_cast<int>(n));
      }
    }
    std::vector<char> drawn(m_.nodes.size(), 0);
    std::vector<int> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      if (n < 0 || static_cast<std::size_t>(n) >= m_.nodes.size()) {
        return "the scene refers to node " + std::to_string(n) + ", which does not exist";
      }
      if (drawn[static_cast<std::size_t>(n)]) continue;
      drawn[static_cast<std::size_t>(n)] = 1;
      const tinygltf::Node& node = m_.nodes[static_cast<std::size_t>(n)];
      if (node.mesh >= 0) {
        problem = add_mesh(node, n);
        if (!problem.empty()) return problem;
      }
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back(*it);
    }
    if (!m_.skins.empty()) {
      out_.warnings.push_back("the file's skin was dropped; the model is rigged afresh");
    }
    if (!m_.animations.empty()) {
      out_.warnings.push_back(std::to_string(m_.animations.size()) + " animation(s) dropped");
    }
    if (has_morph_targets_) out_.warnings.push_back("morph targets dropped");
    for (const std::string& extension : m_.extensionsUsed) {
      if (extension != "KHR_mesh_quantization") {
        out_.warnings.push_back("the extension " + extension + " is not kept");
      }
    }
    return {};
  }

 private:
  std::string compute_world_matrices() {
    const std::size_t n = m_.nodes.size();
    parent_.assign(n, -1);
    for (std::size_t p = 0; p < n; ++p) {
      for (int c : m_.nodes[p].children) {
        if (c < 0 || static_cast<std::size_t>(c) >= n) {
          return "node " + std::to_string(p) + " has child " + std::to_string(c) +
                 ", which does not exist";
        }
        if (parent_[static_cast<std::size_t>(c)] >= 0 || static_cast<std::size_t>(c) == p) {
          return "node " + std::to_string(c) +
                 " has more than one parent (the node graph is not a "
                 "tree)";
        }
        parent_[static_cast<std::size_t>(c)] = static_cast<int>(p);
      }
    }
    // Resolve in an order where parents come first; a cycle leaves nodes unresolved.
    world_.assign(n, glm::dmat4(1.0));
    std::vector<char> done(n, 0);
    std::vector<int> stack;
    std::size_t resolved = 0;
    for (std::size_t r = 0; r < n; ++r) {
      if (parent_[r] >= 0) continue;
      stack.push_back(static_cast<int>(r));
      while (!stack.empty()) {
        const auto i = static_cast<std::size_t>(stack.back());
        stack.pop_back();
        const glm::dmat4 parent_world =
            parent_[i] < 0 ? glm::dmat4(1.0) : world_[static_cast<std::size_t>(parent_[i])];
        world_[i] = parent_world * local_matrix(m_.nodes[i]);
        done[i] = 1;
        ++resolved;
        for (int c : m_.nodes[i].children) stack.push_back(c);
      }
    }
    if (resolved != n) return "the node graph has a cycle";
    return {};
  }

  void copy_images_and_materials() {
    Model& model = out_.model;
    std::vector<int> usable(m_.images.size(), -1);
    for (std::size_t i = 0; i < m_.images.size(); ++i) {
      const tinygltf::Image& src = m_.images[i];
      Image image;
      image.name = src.name;
      const auto enc = stash_.encoded.find(static_cast<int>(i));
      if (enc != stash_.encoded.end()) image.encoded = enc->second;
      if (src.component == 4 && src.bits == 8 && src.width > 0 && src.height > 0 &&
          src.image.size() ==
              static_cast<std::size_t>(src.width) * static_cast<std::size_t>(src.height) * 4) {
        image.width = src.width;
        image.height = src.height;
        image.rgba = src.image;
      }
      if (image.encoded.size() >= 4 && image.encoded[0] == 0x89 && image.encoded[1] == 'P') {
        image.mime_type = "image/png";
      } else if (image.encoded.size() >= 3 && image.encoded[0] == 0xFF &&
                 image.encoded[1] == 0xD8) {
        image.mime_type = "image/jpeg";
      }
      if (image.rgba.empty() || image.mime_type.empty()) continue;  // warned in decode_image
      usable[i] = static_cast<int>(model.images.size());
      model.images.push_back(std::move(image));
    }
    for (const tinygltf::Sampler& s : m_.samplers) {
      model.samplers.push_back({s.magFilter, s.minFilter, s.wrapS, s.wrapT});
    }
    std::vector<int> texture_map(m_.textures.size(), -1);
    for (std::size_t t = 0; t < m_.textures.size(); ++t) {
      const tinygltf::Texture& src = m_.textures[t];
      if (src.source < 0 || static_cast<std::size_t>(src.source) >= usable.size() ||
          usable[static_cast<std::size_t>(src.source)] < 0) {
        continue;
      }
      Texture texture;
      texture.image = usable[static_cast<std::size_t>(src.source)];
      if (src.sampler >= 0 && static_cast<std::size_t>(src.sampler) < model.samplers.size()) {
        texture.sampler = src.sampler;
      }
      texture_map[t] = static_cast<int>(model.textures.size());
      model.textures.push_back(texture);
    }
    const auto ref = [&](int index, int uv_set, double scale) {
      TextureRef r;
      if (index >= 0 && static_cast<std::size_t>(index) < texture_map.size()) {
        r.texture = texture_map[static_cast<std::size_t>(index)];
      }
      r.uv_set = std::max(0, uv_set);
      r.scale = static_cast<float>(scale);
      return r;
    };
    for (const tinygltf::Material& src : m_.materials) {
      Material mat;
      mat.name = src.name;
      const auto& pbr = src.pbrMetallicRoughness;
      if (pbr.baseColorFactor.size() == 4) {
        mat.base_color = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                   pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
      }
      mat.base_color_texture = ref(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, 1.0);
      mat.metallic = static_cast<float>(pbr.metallicFactor);
      mat.roughness = static_cast<float>(pbr.roughnessFactor);
      mat.metallic_roughness_texture =
          ref(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord, 1.0);
      mat.normal_texture =
          ref(src.normalTexture.index, src.normalTexture.texCoord, src.normalTexture.scale);
      mat.occlusion_texture = ref(src.occlusionTexture.index, src.occlusionTexture.texCoord,
                                  src.occlusionTexture.strength);
      mat.emissive_texture = ref(src.emissiveTexture.index, src.emissiveTexture.texCoord, 1.0);
      if (src.emissiveFactor.size() == 3) {
        mat.emissive =
            glm::vec3(src.emissiveFactor[0], src.emissiveFactor[1], src.emissiveFactor[2]);
      }
      mat.alpha_mode = src.alphaMode == "MASK"    ? AlphaMode::Mask
                       : src.alphaMode == "BLEND" ? AlphaMode::Blend
                                                  : AlphaMode::Opaque;
      mat.alpha_cutoff = static_cast<float>(src.alphaCutoff);
      mat.double_sided = src.doubleSided;
      model.materials.push_back(mat);
    }
  }

  // The matrices a skinned primitive's vertices are blended with (joint world times inverse
  // bind), or empty when the node has no usable skin.
  std::vector<glm::dmat4> joint_matrices(const tinygltf::Node& node) {
    std::vector<glm::dmat4> result;
    if (node.skin < 0 || static_cast<std::size_t>(node.skin) >= m_.skins.size()) return result;
    const tinygltf::Skin& skin = m_.skins[static_cast<std::size_t>(node.skin)];
    std::vector<double> ibm;
    int comps = 0;
    if (skin.inverseBindMatrices >= 0) {
      if (!read_accessor(m_, skin.inverseBindMatrices, ibm, comps).empty() || comps != 16 ||
          ibm.size() / 16 < skin.joints.size()) {
        return result;
      }
    }
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
      const int jn = skin.joints[j];
      if (jn < 0 || static_cast<std::size_t>(jn) >= world_.size()) return {};
      glm::dmat4 inverse_bind(1.0);
      if (!ibm.empty()) inverse_bind = glm::make_mat4(ibm.data() + 16 * j);
      result.push_back(world_[static_cast<std::size_t>(jn)] * inverse_bind);
    }
    return result;
  }

  std::string add_mesh(const tinygltf::Node& node, int node_index) {
    if (static_cast<std::size_t>(node.mesh) >= m_.meshes.size()) {
      return "node " + std::to_string(node_index) + " refers to mesh " + std::to_string(node.mesh) +
             ", which does not exist";
    }
    const tinygltf::Mesh& mesh = m_.meshes[static_cast<std::size_t>(node.mesh)];
    const glm::dmat4& world = world_[static_cast<std::size_t>(node_index)];
    const std::vector<glm::dmat4> joints = joint_matrices(node);
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string label = "mesh " + std::to_string(node.mesh) +
                                (mesh.name.empty() ? "" : " ('" + mesh.name + "')") +
                                " primitive " + std::to_string(p);
      if (!prim.targets.empty()) has_morph_targets_ = true;
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        out_.warnings.push_back(label + " draws points or lines; skipped");
        continue;
      }
      const auto position = prim.attributes.find("POSITION");
      if (position == prim.attributes.end()) {
        out_.warnings.push_back(label + " has no POSITION; skipped");
        continue;
      }
      std::vector<double> values;
      int comps = 0;
      std::string problem = check_budget(prim, position->second, label);
      if (!problem.empty()) return problem;
      problem = read_accessor(m_, position->second, values, comps);
      if (!problem.empty()) return label + ": POSITION " + problem;
      if (comps != 3) return label + ": POSITION is not a vec3";
      const std::size_t n = values.size() / 3;
      if (n > std::numeric_limits<std::uint32_t>::max()) return label + " has too many vertices";
      Mesh out;
      out.name = mesh.name.empty() ? node.name : mesh.name;
      out.material =
          prim.material >= 0 && static_cast<std::size_t>(prim.material) < m_.materials.size()
              ? prim.material
              : -1;
      out.positions.resize(n);
      for (std::size_t v = 0; v < n; ++v) {
        out.positions[v] = glm::vec3(values[3 * v], values[3 * v + 1], values[3 * v + 2]);
      }
      const auto attribute = [&](const char* name, int want_min, int want_max,
                                 std::vector<double>& data) -> int {
        const auto it = prim.attributes.find(name);
        if (it == prim.attributes.end()) return 0;
        int c = 0;
        const std::string why = read_accessor(m_, it->second, data, c);
        if (!why.empty() || c < want_min || c > want_max ||
            data.size() / static_cast<std::size_t>(c) != n) {
          out_.warnings.push_back(label + ": " + name + " is unusable and was left out" +
                                  (why.empty() ? "" : " (" + why + ")"));
          return 0;
        }
        return c;
      };
      if (attribute("NORMAL", 3, 3, values) == 3) {
        out.normals.resize(n);
        for (std::size_t v = 0; v < n; ++v) {
          out.normals[v] = glm::vec3(values[3 * v], values[3 * v + 1], values[3 * v + 2]);
        }
      }
      if (attribute("TEXCOORD_0", 2, 2, values) == 2) {
        out.uvs.resize(n);
        for (std::size_t v = 0; v < n; ++v)
          out.uvs[v] = glm::vec2(values[2 * v], values[2 * v + 1]);
      }
      if (const int c = attribute("COLOR_0", 3, 4, values); c > 0) {
        out.colors.resize(n);
        for (std::size_t v = 0; v < n; ++v) {
          const double* x = values.data() + v * static_cast<std::size_t>(c);
          out.colors[v] = glm::vec4(x[0], x[1], x[2], c == 4 ? x[3] : 1.0);
        }
      }
      std::vector<std::uint32_t> stream;
      if (prim.indices >= 0) {
        problem = read_accessor(m_, prim.indices, values, comps);
        if (!problem.empty()) return label + ": indices " + problem;
        const int type = m_.accessors[static_cast<std::size_t>(prim.indices)].componentType;
        if (comps != 1 || (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                           type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                           type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
          return label + ": indices are not unsigned integer scalars";
        }
        stream.resize(values.size());
        for (std::size_t i = 0; i < values.size(); ++i) {
          if (values[i] >= static_cast<double>(n)) {
            return label + ": index " + std::to_string(static_cast<std::uint64_t>(values[i])) +
                   " is out of range (" + std::to_string(n) + " vertices)";
          }
          stream[i] = static_cast<std::uint32_t>(values[i]);
        }
      } else {
        stream.resize(n);
        for (std::size_t i = 0; i < n; ++i) stream[i] = static_cast<std::uint32_t>(i);
      }
      out.indices = triangle_list(stream, prim.mode);
      if (prim.mode == TINYGLTF_MODE_TRIANGLES && stream.size() % 3 != 0) {
        out_.warnings.push_back(label + " has " + std::to_string(stream.size() % 3) +
                                " index(es) after its last whole triangle; ignored");
      }
      if (out.indices.empty()) continue;
      problem = place(out, prim, world, joints, label);
      if (!problem.empty()) return problem;
      out_.model.meshes.push_back(std::move(out));
    }
    return {};
  }

  // Moves a primitive into model coordinates: by its node's world matrix, or for a skinned
  // primitive by the skin at the pose the file's nodes describe (what a viewer shows).
  std::string place(Mesh& mesh, const tinygltf::Primitive& prim, const glm::dmat4& world,
                    const std::vector<glm::dmat4>& joints, const std::string& label) {
    const std::size_t n = mesh.positions.size();
    std::vector<glm::dmat4> per_vertex;
    if (!joints.empty()) {
      const auto ji = prim.attributes.find("JOINTS_0");
      const auto wi = prim.attributes.find("WEIGHTS_0");
      std::vector<double> jv;
      std::vector<double> wv;
      int jc = 0;
      int wc = 0;
      if (ji != prim.attributes.end() && wi != prim.attributes.end() &&
          read_accessor(m_, ji->second, jv, jc).empty() &&
          read_accessor(m_, wi->second, wv, wc).empty() && jc == 4 && wc == 4 &&
          jv.size() == 4 * n && wv.size() == 4 * n) {
        per_vertex.resize(n);
        for (std::size_t v = 0; v < n && !per_vertex.empty(); ++v) {
          glm::dmat4 blend(0.0);
          double total = 0.0;
          for (std::size_t k = 0; k < 4; ++k) {
            const double w = wv[4 * v + k];
            const double j = jv[4 * v + k];
            if (!(w > 0.0)) continue;
            if (j >= static_cast<double>(joints.size())) {
              return label + ": JOINTS_0 refers to joint " +
                     std::to_string(static_cast<std::uint64_t>(j)) + " of a skin with " +
                     std::to_string(joints.size());
            }
            blend += joints[static_cast<std::size_t>(j)] * w;
            total += w;
          }
          per_vertex[v] = total > 0.0 ? blend / total : world;
        }
      }
    }
    const auto matrix = [&](std::size_t v) -> const glm::dmat4& {
      return per_vertex.empty() ? world : per_vertex[v];
    };
    const glm::dmat3 world_normal = glm::transpose(glm::inverse(glm::dmat3(world)));
    for (std::size_t v = 0; v < n; ++v) {
      const glm::dmat4& m = matrix(v);
      mesh.positions[v] = glm::vec3(m * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0));
      if (!mesh.normals.empty()) {
        const glm::dmat3 nm =
            per_vertex.empty() ? world_normal : glm::transpose(glm::inverse(glm::dmat3(m)));
        glm::dvec3 normal = nm * glm::dvec3(mesh.normals[v]);
        const double len = glm::length(normal);
        mesh.normals[v] =
            len > 0.0 && std::isfinite(len) ? glm::vec3(normal / len) : glm::vec3(0.0f, 0.0f, 1.0f);
      }
    }
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      if (glm::determinant(glm::dmat3(matrix(mesh.indices[t]))) < 0.0) {
        std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
      }
    }
    return {};
  }

  // Refuses a primitive that would take the model past the vertex or triangle limit, before its
  // accessors are read.
  std::string check_budget(const tinygltf::Primitive& prim, int position, const std::string& label) {
    std::uint64_t vertices = 0;
    if (position >= 0 && static_cast<std::size_t>(position) < m_.accessors.size()) {
      vertices = m_.accessors[static_cast<std::size_t>(position)].count;
    }
    std::uint64_t corners = vertices;
    if (prim.indices >= 0 && static_cast<std::size_t>(prim.indices) < m_.accessors.size()) {
      corners = m_.accessors[static_cast<std::size_t>(prim.indices)].count;
    }
    const std::uint64_t triangles = prim.mode == TINYGLTF_MODE_TRIANGLES ? corners / 3 : corners;
    if (vertices > limits_.max_vertices - std::min(vertices_, limits_.max_vertices)) {
      return label + " has " + std::to_string(vertices) + " vertices, which takes the model past " +
             std::to_string(limits_.max_vertices) +
             ", the most Posable opens (its memory budget on a phone)";
    }
    if (triangles > limits_.max_triangles - std::min(triangles_, limits_.max_triangles)) {
      return label + " has " + std::to_string(triangles) +
             " triangles, which takes the model past " + std::to_string(limits_.max_triangles) +
             ", the most Posable opens (its memory budget on a phone)";
    }
    vertices_ += static_cast<std::size_t>(vertices);
    triangles_ += static_cast<std::size_t>(triangles);
    return {};
  }

  const tinygltf::Model& m_;
  const ImageStash& stash_;
  const ImportLimits& limits_;
  std::size_t vertices_ = 0;
  std::size_t triangles_ = 0;
  LoadResult& out_;
  std::vector<int> parent_;
  std::vector<glm::dmat4> world_;
  bool has_morph_targets_ = false;
};

}  // namespace

void read_gltf(const std::string& path, const Bytes& bytes, bool binary,
               const ImportLimits& limits, LoadResult& out) {
  std::size_t json_at = 0;
  std::size_t json_size = bytes.size();
  if (binary) {
    out.error = check_glb(bytes, json_at, json_size);
    if (!out.ok()) return;
  }
  if (json_size > limits.max_json_bytes) {
    out.error = "the glTF JSON has " + std::to_string(json_size) + " bytes, more than the " +
                std::to_string(limits.max_json_bytes) +
                " Posable reads (its memory budget on a phone)";
    return;
  }
  out.error = check_json(reinterpret_cast<const char*>(bytes.data()) + json_at, json_size);
  if (!out.ok()) return;

  Sandbox box;
  std::error_code ec;
  box.root = fs::weakly_canonical(fs::absolute(fs::path(path), ec).parent_path(), ec);
  if (ec) {
    out.error = "can't resolve the model's folder (" + ec.message() + ")";
    return;
  }
  ImageStash stash{limits, {}, {}, 0};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&sandbox_exists, &sandbox_expand, &sandbox_read, &sandbox_write, &box});
  loader.SetImageLoader(&decode_image, &stash);
  tinygltf::Model gltf;
  std::string err;
  std::string warn;
  const std::string base = box.root.string();
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
    out.error = "the file is too large for glTF";
    return;
  }
  const auto size = static_cast<unsigned int>(bytes.size());
  const bool loaded =
      binary ? loader.LoadBinaryFromMemory(&gltf, &err, &warn, bytes.data(), size, base)
             : loader.LoadASCIIFromString(&gltf, &err, &warn,
                                          reinterpret_cast<const char*>(bytes.data()), size, base);
  if (!box.violation.empty()) {
    out.error = "a URI leads outside the model's folder (" + box.violation + ")";
    return;
  }
  if (!loaded) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    if (err.size() > 300) err = err.substr(0, 300) + "...";  // it may quote a whole data: URI
    out.error = "not a valid glTF file: " + (err.empty() ? std::string("unknown error") : err);
    return;
  }
  if (!warn.empty()) {
    std::size_t start = 0;
    while (start < warn.size()) {
      std::size_t end = warn.find('\n', start);
      if (end == std::string::npos) end = warn.size();
      if (end > start)
        out.warnings.push_back(warn.substr(start, std::min<std::size_t>(end - start, 300)));
      start = end + 1;
    }
  }
  Converter converter(gltf, stash, limits, out);
  out.error = converter.run();
  out.warnings.insert(out.warnings.end(), stash.warnings.begin(), stash.warnings.end());
  if (!gltf.scenes.empty() || !gltf.nodes.empty()) {
    if (gltf.asset.version.rfind("2", 0) != 0) {
      out.warnings.push_back("asset.version is '" + gltf.asset.version + "', read as 2.0");
    }
  }
}

}  // namespace posable::scene::detail
