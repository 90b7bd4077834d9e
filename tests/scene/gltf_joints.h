#pragma once
// Reading a skin back from a glTF file as any viewer would: each joint node's world transform
// through its chain of parents, and the skin's inverse bind matrices. For checks of exported
// rigs against Posable's own pose and palette.

#include <tiny_gltf.h>

#include <cstring>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <vector>

namespace posable::test {

inline glm::mat4 node_local(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::mat4 m(1.0f);
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = static_cast<float>(node.matrix[std::size_t(i)]);
    return m;
  }
  glm::mat4 m(1.0f);
  if (node.scale.size() == 3) {
    m = glm::mat4(glm::vec4(float(node.scale[0]), 0, 0, 0),
                  glm::vec4(0, float(node.scale[1]), 0, 0),
                  glm::vec4(0, 0, float(node.scale[2]), 0), glm::vec4(0, 0, 0, 1));
  }
  if (node.rotation.size() == 4) {
    const glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                      float(node.rotation[2]));
    m = glm::mat4_cast(q) * m;
  }
  if (node.translation.size() == 3) {
    m[3] = glm::vec4(float(node.translation[0]), float(node.translation[1]),
                     float(node.translation[2]), 1.0f);
  }
  return m;
}

/// World transform of every node (the scene's roots have no parent transform).
inline std::vector<glm::mat4> node_globals(const tinygltf::Model& m) {
  std::vector<int> parent(m.nodes.size(), -1);
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    for (int c : m.nodes[n].children) parent[static_cast<std::size_t>(c)] = static_cast<int>(n);
  }
  std::vector<glm::mat4> out(m.nodes.size());
  std::vector<bool> done(m.nodes.size(), false);
  auto solve = [&](auto&& self, std::size_t n) -> glm::mat4 {
    if (done[n]) return out[n];
    const glm::mat4 local = node_local(m.nodes[n]);
    out[n] = parent[n] < 0 ? local : self(self, static_cast<std::size_t>(parent[n])) * local;
    done[n] = true;
    return out[n];
  };
  for (std::size_t n = 0; n < m.nodes.size(); ++n) solve(solve, n);
  return out;
}

/// The skin's inverse bind matrices (column-major floats in the file).
inline std::vector<glm::mat4> inverse_binds(const tinygltf::Model& m, const tinygltf::Skin& skin) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(skin.inverseBindMatrices));
  const tinygltf::BufferView& v = m.bufferViews.at(static_cast<std::size_t>(a.bufferView));
  const unsigned char* data =
      m.buffers.at(static_cast<std::size_t>(v.buffer)).data.data() + v.byteOffset + a.byteOffset;
  std::vector<glm::mat4> out(a.count);
  for (std::size_t j = 0; j < a.count; ++j) std::memcpy(&out[j][0][0], data + 64 * j, 64);
  return out;
}

/// Largest difference between two matrices' entries.
inline float max_difference(const glm::mat4& a, const glm::mat4& b) {
  float d = 0.0f;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  }
  return d;
}

}  // namespace posable::test
