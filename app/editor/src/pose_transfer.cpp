#include <editor/pose_transfer.h>

#include <cassert>
#include <cmath>

#include <Eigen/Dense>
#include <glm/gtc/quaternion.hpp>

#include <scene/skinning.h>

namespace posable::editor {
namespace {

// Weighted least-squares rigid motion (Kabsch) taking `from` to `to`; identity when there is
// nothing to fit. The Eigen <-> GLM crossing stays inside this function.
glm::mat4 fit_rigid(const std::vector<glm::vec3>& from, const std::vector<glm::vec3>& to,
                    const std::vector<float>& weight) {
  double total = 0.0;
  Eigen::Vector3d ca = Eigen::Vector3d::Zero();
  Eigen::Vector3d cb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    const double w = weight[i];
    total += w;
    ca += w * Eigen::Vector3d(from[i].x, from[i].y, from[i].z);
    cb += w * Eigen::Vector3d(to[i].x, to[i].y, to[i].z);
  }
  if (total <= 0.0) return glm::mat4(1.0f);
  ca /= total;
  cb /= total;
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    const Eigen::Vector3d a = Eigen::Vector3d(from[i].x, from[i].y, from[i].z) - ca;
    const Eigen::Vector3d b = Eigen::Vector3d(to[i].x, to[i].y, to[i].z) - cb;
    h += weight[i] * a * b.transpose();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  // A reflection is never a motion: flip the least significant axis instead.
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0) d(2, 2) = -1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  const Eigen::Vector3d t = cb - r * ca;
  glm::mat4 m(1.0f);
  for (int c = 0; c < 3; ++c) {
    for (int row = 0; row < 3; ++row) m[c][row] = static_cast<float>(r(row, c));
    m[3][c] = static_cast<float>(t(c));
  }
  return m;
}

}  // namespace

std::vector<glm::vec3> posed_positions(const scene::Model& model, const scene::Pose& pose) {
  const std::vector<glm::mat4> palette = scene::skinning_palette(model.skeleton, pose);
  std::vector<glm::vec3> out;
  out.reserve(model.vertex_count());
  for (const scene::Mesh& mesh : model.meshes) {
    const scene::SkinnedVertices skinned =
        scene::skin_mesh(mesh, palette, scene::SkinningMethod::Linear);
    out.insert(out.end(), skinned.positions.begin(), skinned.positions.end());
  }
  return out;
}

scene::Pose fit_pose(const scene::Model& to, const std::vector<glm::vec3>& target) {
  const scene::Skeleton& skeleton = to.skeleton;
  const std::size_t joints = skeleton.joints.size();
  assert(target.size() == to.vertex_count());

  // Per joint: the rest vertices it moves, their targets and its weight on each.
  std::vector<std::vector<glm::vec3>> from(joints), onto(joints);
  std::vector<std::vector<float>> weight(joints);
  std::size_t v = 0;
  for (const scene::Mesh& mesh : to.meshes) {
    const bool second = mesh.has_second_influences();
    for (std::size_t i = 0; i < mesh.positions.size(); ++i, ++v) {
      for (int k = 0; k < (second ? 8 : 4); ++k) {
        const std::size_t j = k < 4 ? mesh.joints[i][k] : mesh.joints_1[i][k - 4];
        const float w = k < 4 ? mesh.weights[i][k] : mesh.weights_1[i][k - 4];
        if (w <= 0.0f || j >= joints) continue;
        from[j].push_back(mesh.positions[i]);
        onto[j].push_back(target[v]);
        weight[j].push_back(w * w * w);  // vertices the joint owns outright count most
      }
    }
  }

  // Palette entry of each joint (global * inverse bind); a joint without vertices moves as its
  // parent does, so its subtree is not torn off.
  std::vector<glm::mat4> motion(joints, glm::mat4(1.0f));
  for (std::size_t j = 0; j < joints; ++j) {
    const int parent = skeleton.joints[j].parent;
    if (from[j].size() >= 3) {
      motion[j] = fit_rigid(from[j], onto[j], weight[j]);
    } else if (parent >= 0) {
      motion[j] = motion[static_cast<std::size_t>(parent)];
    }
  }

  scene::Pose pose;
  pose.local.resize(joints);
  std::vector<glm::mat4> global(joints);
  for (std::size_t j = 0; j < joints; ++j) {
    const scene::Joint& joint = skeleton.joints[j];
    // Rest frames are translations, so global = motion * translate(rest_position).
    glm::mat4 g = motion[j];
    g[3] = motion[j] * glm::vec4(joint.rest_position, 1.0f);
    global[j] = g;
    const glm::mat4 local =
        joint.parent < 0 ? g : glm::inverse(global[static_cast<std::size_t>(joint.parent)]) * g;
    pose.local[j].rotation = glm::normalize(glm::quat_cast(glm::mat3(local)));
    pose.local[j].translation = glm::vec3(local[3]);
  }
  return pose;
}

scene::Model bake_pose(const scene::Model& model, const scene::Pose& pose) {
  scene::Model baked = model;
  const std::vector<glm::mat4> palette = scene::skinning_palette(model.skeleton, pose);
  for (scene::Mesh& mesh : baked.meshes) {
    scene::SkinnedVertices skinned = scene::skin_mesh(mesh, palette, scene::SkinningMethod::Linear);
    mesh.positions = std::move(skinned.positions);
    if (!skinned.normals.empty()) mesh.normals = std::move(skinned.normals);
    mesh.joints.clear();
    mesh.weights.clear();
    mesh.joints_1.clear();
    mesh.weights_1.clear();
  }
  baked.skeleton.joints.clear();
  return baked;
}

}  // namespace posable::editor
