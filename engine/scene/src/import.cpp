#include <scene/import.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <new>
#include <string_view>

#include "import_formats.h"

namespace posable::scene {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string read_file(const std::string& path, std::uint64_t max_bytes, detail::Bytes& bytes) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return "the file does not exist";
  if (fs::is_directory(status)) return "this is a folder, not a file";
  if (!fs::is_regular_file(status)) return "this is not a regular file";
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return "can't read the file size (" + ec.message() + ")";
  if (size > max_bytes) {
    return "the file has " + std::to_string(size) + " bytes, more than the " +
           std::to_string(max_bytes) + " Posable reads";
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return "the file can't be opened for reading";
  bytes.resize(static_cast<std::size_t>(size));
  if (size > 0 &&
      !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
    return "reading the file failed";
  }
  return {};
}

bool starts_like_json(const detail::Bytes& bytes) {
  for (std::uint8_t c : bytes) {
    if (c == '{') return true;
    if (!std::isspace(c) && c != 0xEF && c != 0xBB && c != 0xBF) return false;  // BOM allowed
  }
  return false;
}

// Checks what every reader must guarantee, so the rest of the program may rely on it.
std::string check_model(const Model& model, const ImportLimits& limits) {
  if (model.vertex_count() > limits.max_vertices) {
    return "the model has " + std::to_string(model.vertex_count()) + " vertices, more than the " +
           std::to_string(limits.max_vertices) + " Posable opens (its memory budget on a phone)";
  }
  if (model.triangle_count() > limits.max_triangles) {
    return "the model has " + std::to_string(model.triangle_count()) +
           " triangles, more than the " + std::to_string(limits.max_triangles) +
           " Posable opens (its memory budget on a phone)";
  }
  std::size_t triangles = 0;
  for (const Mesh& mesh : model.meshes) {
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const glm::vec3& p = mesh.positions[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        return "vertex " + std::to_string(v) + " of mesh '" + mesh.name +
               "' has a NaN or infinite coordinate";
      }
    }
    if (mesh.indices.size() % 3 != 0) return "mesh '" + mesh.name + "' has a partial triangle";
    for (std::uint32_t i : mesh.indices) {
      if (i >= mesh.positions.size()) {
        return "mesh '" + mesh.name + "' has index " + std::to_string(i) + " but only " +
               std::to_string(mesh.positions.size()) + " vertices";
      }
    }
    triangles += mesh.indices.size() / 3;
  }
  if (triangles == 0) return "the file holds no triangles";
  return {};
}

LoadResult load(const std::string& path, const ImportLimits& limits, Images images) {
  LoadResult result;
  detail::Bytes bytes;
  result.error = read_file(path, limits.max_file_bytes, bytes);
  if (!result.ok()) return result;
  if (bytes.empty()) {
    result.error = "the file is empty";
    return result;
  }
  const std::string ext = lower(fs::path(path).extension().string());
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const bool glb_magic =
      bytes.size() >= 4 && bytes[0] == 'g' && bytes[1] == 'l' && bytes[2] == 'T' && bytes[3] == 'F';
  if (glb_magic) {
    detail::read_gltf(path, bytes, true, limits, images, result);
  } else if (ext == ".glb") {
    result.error = "not a GLB file (it does not start with the magic 'glTF')";
  } else if (ext == ".gltf" || (starts_like_json(bytes) && ext != ".obj" && ext != ".off" &&
                                ext != ".ply" && ext != ".stl")) {
    detail::read_gltf(path, bytes, false, limits, images, result);
  } else if (ext == ".obj") {
    detail::read_obj(text, limits, result);
  } else if (ext == ".ply") {
    detail::read_ply(bytes, limits, result);
  } else if (ext == ".off") {
    detail::read_off(text, limits, result);
  } else if (ext == ".stl") {
    detail::read_stl(bytes, limits, result);
  } else {
    result.error =
        "unknown file type '" + ext + "' (Posable reads .gltf, .glb, .obj, .ply, .off and .stl)";
  }
  for (std::size_t m = 0; m < result.model.meshes.size(); ++m) {
    if (result.model.meshes[m].name.empty()) {
      result.model.meshes[m].name = "mesh_" + std::to_string(m);
    }
  }
  if (result.ok()) result.error = check_model(result.model, limits);
  return result;
}

}  // namespace

LoadResult load_model(const std::string& path, const ImportLimits& limits, Images images) {
  LoadResult result;
  try {
    result = load(path, limits, images);
  } catch (const std::bad_alloc&) {
    result = {};
    result.error = "ran out of memory while reading (the file claims more data than fits)";
  } catch (const std::exception& e) {
    result = {};
    result.error = std::string("reading failed: ") + e.what();
  } catch (...) {
    result = {};
    result.error = "reading failed with an unknown error";
  }
  if (!result.ok()) {
    result.model = {};
    result.error = path + ": " + result.error;
    return result;
  }
  result.model.source_path = path;
  if (result.model.name.empty()) result.model.name = fs::path(path).stem().string();
  return result;
}

}  // namespace posable::scene
