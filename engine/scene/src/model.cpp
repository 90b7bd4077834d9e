#include <scene/model.h>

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

}  // namespace posable::scene
