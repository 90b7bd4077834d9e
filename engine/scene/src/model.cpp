#include <scene/model.h>

#include <limits>

namespace posable::scene {

std::vector<glm::vec3> Mesh::area_weighted_normals() const {
  std::vector<glm::vec3> out(positions.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t a = indices[t];
    const std::uint32_t b = indices[t + 1];
    const std::uint32_t c = indices[t + 2];
    if (a >= out.size() || b >= out.size() || c >= out.size()) continue;
    // The cross product's length is twice the triangle's area: the weight comes for free.
    const glm::vec3 n = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
    out[a] += n;
    out[b] += n;
    out[c] += n;
  }
  for (glm::vec3& n : out) {
    const float len = glm::length(n);
    n = len > 0.0f ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return out;
}

std::size_t Model::vertex_count() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes) n += m.positions.size();
  return n;
}

std::size_t Model::triangle_count() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes) n += m.indices.size() / 3;
  return n;
}

std::pair<glm::vec3, glm::vec3> Model::bounds() const {
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  for (const Mesh& m : meshes) {
    for (const glm::vec3& p : m.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  if (lo.x > hi.x) return {glm::vec3(0.0f), glm::vec3(0.0f)};
  return {lo, hi};
}

}  // namespace posable::scene
