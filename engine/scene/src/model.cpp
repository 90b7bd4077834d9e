#include <scene/model.h>

#include <limits>

namespace posable::scene {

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
