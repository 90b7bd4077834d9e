#pragma once
// CPU reference skinning: linear blend skinning (LBS) and dual-quaternion skinning (DQS) of a
// mesh's rest-pose positions and normals by a joint palette (scene::skinning_palette). The GPU
// skinning in posable::render evaluates the same formulas, and its tests compare against these.
// Thread-safe: pure functions over plain data.

#include <scene/model.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <vector>

namespace posable::scene {

enum class SkinningMethod {
  Linear,          // blend the palette matrices by the weights (fast, collapses under twist)
  DualQuaternion,  // blend unit dual quaternions (keeps volume under rotation; rigid parts only)
};

/// A rigid transform as a unit dual quaternion: `real` is the rotation, `dual` is
/// 0.5 * (0, t) * real for translation t.
struct DualQuaternion {
  glm::quat real{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat dual{0.0f, 0.0f, 0.0f, 0.0f};
};

/// The dual quaternion of the rigid part of `transform` (rotation from its upper 3x3, which is
/// orthonormalised first; scale and shear are dropped) and its translation.
DualQuaternion to_dual_quaternion(const glm::mat4& transform);

/// Rest-pose positions and normals moved by a palette.
struct SkinnedVertices {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // unit length; empty when the mesh has no normals
};

/// Skins `mesh` by `palette` (one matrix per joint, as from skinning_palette).
///
/// LBS: p' = M p with M = sum_i w_i palette[j_i]; n' = normalize(cofactor(M3x3) n), the exact
/// normal transform of the blended matrix. DQS: the influences' dual quaternions are blended with
/// each sign flipped to the hemisphere of the first influence with a nonzero weight, normalised
/// by the real part's length, and applied to p and (rotation only) to n.
///
/// The influences are the 4 of joints/weights and, where the mesh has them, the 4 of
/// joints_1/weights_1. Weights are used as given (they should sum to 1). A mesh without a skin
/// (empty joints or weights) comes back unchanged; influences of zero weight or whose joint index
/// is outside the palette are skipped rather than read out of bounds.
SkinnedVertices skin_mesh(const Mesh& mesh, const std::vector<glm::mat4>& palette,
                          SkinningMethod method);

}  // namespace posable::scene
