#include "mesh_builder.h"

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

}  // namespace

bool MeshBuilder::corner(std::uint32_t v, const glm::vec2* uv, const glm::vec3* normal,
                         std::uint32_t& out) {
  if (first_.size() < positions.size()) first_.resize(positions.size(), none);
  const glm::vec2 u = uv ? *uv : (uvs.empty() ? glm::vec2(0.0f) : uvs[v]);
  const glm::vec3 n = normal ? *normal : (normals.empty() ? glm::vec3(0.0f) : normals[v]);
  corner_uvs_ = corner_uvs_ || uv != nullptr;
  corner_normals_ = corner_normals_ || normal != nullptr;
  for (std::uint32_t m = first_[v]; m != none; m = next_[m]) {
    if (same(mesh_.uvs[m], u) && same(mesh_.normals[m], n)) {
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
  mesh_.uvs.push_back(u);
  mesh_.normals.push_back(n);
  if (!colors.empty()) mesh_.colors.push_back(colors[v]);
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

Mesh MeshBuilder::finish() {
  Mesh mesh = std::move(mesh_);
  if (uvs.empty() && !corner_uvs_) mesh.uvs.clear();
  if (normals.empty() && !corner_normals_) {
    mesh.normals.clear();
  } else {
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
