#include "mesh_builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace posable::scene::detail {
namespace {

constexpr std::uint32_t none = UINT32_MAX;

// Bitwise, so that a NaN texture coordinate still matches itself.
template <class V>
bool same(const V& a, const V& b) {
  // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison): bits, not values, on purpose
  return std::memcmp(&a, &b, sizeof(V)) == 0;
}

// Mesh vertex m's entry of an attribute array kept empty while all are `fallback`.
template <class V>
V entry(const std::vector<V>& values, std::uint32_t m, const V& fallback) {
  return m < values.size() ? values[m] : fallback;
}

// Sets mesh vertex m's entry (the last vertex so far) of such an array.
template <class V>
void append(std::vector<V>& values, std::uint32_t m, const V& value, const V& fallback,
            std::size_t room) {
  if (values.empty() && same(value, fallback)) return;
  if (values.size() < m) {
    values.reserve(room);
    values.resize(m, fallback);
  }
  values.push_back(value);
}

const glm::vec4 white(1.0f);

}  // namespace

bool MeshBuilder::corner(std::uint32_t v, const glm::vec2* uv, const glm::vec3* normal,
                         std::uint32_t& out) {
  if (first_.size() < positions.size()) first_.resize(positions.size(), none);
  const glm::vec2 u = uv ? *uv : (uvs.empty() ? glm::vec2(0.0f) : uvs[v]);
  const glm::vec3 n = normal ? *normal : (normals.empty() ? glm::vec3(0.0f) : normals[v]);
  corner_uvs_ = corner_uvs_ || uv != nullptr;
  corner_normals_ = corner_normals_ || normal != nullptr;
  for (std::uint32_t m = first_[v]; m != none; m = next_[m]) {
    if (same(entry(mesh_.uvs, m, glm::vec2(0.0f)), u) &&
        same(entry(mesh_.normals, m, glm::vec3(0.0f)), n)) {
      out = m;
      return true;
    }
  }
  if (mesh_.positions.size() >= limits_.max_vertices) {
    error_ = "the model has more than " + std::to_string(limits_.max_vertices) +
             " vertices, the most Posable opens (its memory budget on a phone)";
    return false;
  }
  out = static_cast<std::uint32_t>(mesh_.positions.size());
  mesh_.positions.push_back(positions[v]);
  const std::size_t room = mesh_.positions.capacity();
  append(mesh_.uvs, out, u, glm::vec2(0.0f), room);
  append(mesh_.normals, out, n, glm::vec3(0.0f), room);
  append(mesh_.colors, out, colors.empty() ? white : colors[v], white, room);
  // New vertices of a file vertex go to the front of its chain: the latest is the likeliest match.
  next_.push_back(first_[v]);
  first_[v] = out;
  return true;
}

bool MeshBuilder::triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (triangles() >= limits_.max_triangles) {
    error_ = "the model has more than " + std::to_string(limits_.max_triangles) +
             " triangles, the most Posable opens (its memory budget on a phone)";
    return false;
  }
  mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
  return true;
}

bool MeshBuilder::polygon(const std::uint32_t* corners, std::size_t count) {
  if (count < 3) {
    ++skipped_;
    return true;
  }
  for (std::size_t k = 1; k + 1 < count; ++k) {
    if (!triangle(corners[0], corners[k], corners[k + 1])) return false;
  }
  return true;
}

void MeshBuilder::reserve(std::size_t vertices, std::size_t triangles) {
  const std::size_t v = std::min<std::size_t>(vertices, limits_.max_vertices);
  mesh_.positions.reserve(v);
  next_.reserve(v);
  mesh_.indices.reserve(3 * std::min<std::size_t>(triangles, limits_.max_triangles));
}

Mesh MeshBuilder::finish() {
  Mesh mesh = std::move(mesh_);
  const std::size_t count = mesh.positions.size();
  if (uvs.empty() && !corner_uvs_) {
    mesh.uvs.clear();
  } else {
    mesh.uvs.resize(count, glm::vec2(0.0f));
  }
  if (colors.empty()) {
    mesh.colors.clear();
  } else {
    mesh.colors.resize(count, white);
  }
  if (normals.empty() && !corner_normals_) {
    mesh.normals.clear();
  } else {
    mesh.normals.resize(count, glm::vec3(0.0f));
    for (glm::vec3& n : mesh.normals) {
      const float len = glm::length(n);
      n = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
  }
  mesh_ = {};
  first_.clear();
  next_.clear();
  return mesh;
}

}  // namespace posable::scene::detail
