#include <scene/skinning.h>

#include <array>
#include <cstdint>

#include <cmath>

namespace posable::scene {
namespace {

glm::mat3 cofactor(const glm::mat3& m) {
  // The columns of the cofactor matrix are cross products of the columns of m; it equals
  // det(m) * inverse(m)^T, so it transforms normals correctly without dividing by det.
  return {glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1])};
}

glm::vec3 safe_normalize(const glm::vec3& v) {
  const float len = glm::length(v);
  return len > 0.0f ? v / len : v;
}

// Rotation and translation of a unit dual quaternion applied to a point.
glm::vec3 apply(const DualQuaternion& q, const glm::vec3& p) {
  const glm::vec3 r(q.real.x, q.real.y, q.real.z);
  const glm::vec3 d(q.dual.x, q.dual.y, q.dual.z);
  const float rw = q.real.w;
  const float dw = q.dual.w;
  const glm::vec3 rotated = p + 2.0f * glm::cross(r, glm::cross(r, p) + rw * p);
  return rotated + 2.0f * (rw * d - dw * r + glm::cross(r, d));
}

glm::vec3 rotate(const glm::quat& q, const glm::vec3& v) {
  const glm::vec3 r(q.x, q.y, q.z);
  return v + 2.0f * glm::cross(r, glm::cross(r, v) + q.w * v);
}

}  // namespace

DualQuaternion to_dual_quaternion(const glm::mat4& transform) {
  glm::mat3 r(transform);
  // Gram-Schmidt so that a slightly non-orthonormal matrix still gives a unit rotation.
  r[0] = safe_normalize(r[0]);
  r[1] = safe_normalize(r[1] - glm::dot(r[0], r[1]) * r[0]);
  r[2] = glm::cross(r[0], r[1]);
  DualQuaternion q;
  q.real = glm::normalize(glm::quat_cast(r));
  const glm::vec3 t(transform[3]);
  q.dual = 0.5f * (glm::quat(0.0f, t.x, t.y, t.z) * q.real);
  return q;
}

SkinnedVertices skin_mesh(const Mesh& mesh, const std::vector<glm::mat4>& palette,
                          SkinningMethod method) {
  SkinnedVertices out;
  out.positions = mesh.positions;
  out.normals = mesh.normals;
  const std::size_t n = mesh.positions.size();
  if (mesh.joints.size() != n || mesh.weights.size() != n) return out;
  const bool has_normals = mesh.normals.size() == n;

  std::vector<DualQuaternion> dq;
  if (method == SkinningMethod::DualQuaternion) {
    dq.reserve(palette.size());
    for (const glm::mat4& m : palette) dq.push_back(to_dual_quaternion(m));
  }

  const bool second = mesh.has_second_influences();
  const int count = second ? 8 : 4;
  for (std::size_t v = 0; v < n; ++v) {
    // The influences in order: the first set of 4, then the second.
    std::array<std::uint16_t, 8> joints{};
    std::array<float, 8> weights{};
    for (int i = 0; i < 4; ++i) {
      joints[i] = mesh.joints[v][i];
      weights[i] = mesh.weights[v][i];
      if (second) {
        joints[4 + i] = mesh.joints_1[v][i];
        weights[4 + i] = mesh.weights_1[v][i];
      }
    }
    if (method == SkinningMethod::Linear) {
      glm::mat4 m(0.0f);
      for (int i = 0; i < count; ++i) {
        if (joints[i] >= palette.size() || weights[i] == 0.0f) continue;
        m += weights[i] * palette[joints[i]];
      }
      out.positions[v] = glm::vec3(m * glm::vec4(mesh.positions[v], 1.0f));
      if (has_normals) out.normals[v] = safe_normalize(cofactor(glm::mat3(m)) * mesh.normals[v]);
    } else {
      glm::quat real(0.0f, 0.0f, 0.0f, 0.0f);
      glm::quat dual(0.0f, 0.0f, 0.0f, 0.0f);
      glm::quat first(1.0f, 0.0f, 0.0f, 0.0f);
      bool have_first = false;
      for (int i = 0; i < count; ++i) {
        if (joints[i] >= dq.size() || weights[i] == 0.0f) continue;
        const DualQuaternion& q = dq[joints[i]];
        if (!have_first) {
          first = q.real;
          have_first = true;
        }
        const float w = glm::dot(first, q.real) < 0.0f ? -weights[i] : weights[i];
        real = real + w * q.real;
        dual = dual + w * q.dual;
      }
      const float len = glm::length(real);
      if (!have_first || len <= 0.0f) continue;
      const DualQuaternion blended{real / len, dual / len};
      out.positions[v] = apply(blended, mesh.positions[v]);
      if (has_normals) out.normals[v] = safe_normalize(rotate(blended.real, mesh.normals[v]));
    }
  }
  return out;
}

}  // namespace posable::scene
