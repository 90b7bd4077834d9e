#include <editor/model_rig.h>

#include <cassert>

namespace posable::editor {

FlatMesh flatten(const scene::Model& model) {
  FlatMesh flat;
  flat.positions.reserve(3 * model.vertex_count());
  flat.triangles.reserve(3 * model.triangle_count());
  for (const scene::Mesh& mesh : model.meshes) {
    const auto offset = static_cast<std::uint32_t>(flat.positions.size() / 3);
    for (const glm::vec3& p : mesh.positions)
      flat.positions.insert(flat.positions.end(), {p.x, p.y, p.z});
    for (std::uint32_t i : mesh.indices) flat.triangles.push_back(i + offset);
  }
  return flat;
}

void apply_rig(const rigging::Rig& rig, scene::Model& model) {
  assert(rig.joints.size() == model.vertex_count());
  model.skeleton.joints.clear();
  for (std::size_t j = 0; j < rig.position.size(); ++j) {
    scene::Joint joint;
    joint.name = (rig.parent[j] < 0 ? "root_" : "joint_") + std::to_string(j);
    joint.parent = rig.parent[j];
    joint.rest_position =
        glm::vec3(static_cast<float>(rig.position[j].x()), static_cast<float>(rig.position[j].y()),
                  static_cast<float>(rig.position[j].z()));
    joint.radius = static_cast<float>(rig.radius[j]);
    model.skeleton.joints.push_back(joint);
  }
  std::size_t v = 0;
  for (scene::Mesh& mesh : model.meshes) {
    const std::size_t n = mesh.positions.size();
    mesh.joints.resize(n);
    mesh.weights.resize(n);
    // The second set of 4 only where some vertex of the mesh uses it.
    bool second = false;
    for (std::size_t i = 0; i < n && !second; ++i) second = rig.weights[v + i][4] > 0.0f;
    mesh.joints_1.assign(second ? n : 0, glm::u16vec4(0));
    mesh.weights_1.assign(second ? n : 0, glm::vec4(0.0f));
    for (std::size_t i = 0; i < n; ++i, ++v) {
      const auto& j = rig.joints[v];
      const auto& w = rig.weights[v];
      mesh.joints[i] = glm::u16vec4(j[0], j[1], j[2], j[3]);
      mesh.weights[i] = glm::vec4(w[0], w[1], w[2], w[3]);
      if (second) {
        mesh.joints_1[i] = glm::u16vec4(j[4], j[5], j[6], j[7]);
        mesh.weights_1[i] = glm::vec4(w[4], w[5], w[6], w[7]);
      }
    }
  }
}

ModelRigger::Created ModelRigger::create(const scene::Model& model,
                                         const rigging::Progress& progress,
                                         const rigging::RiggerOptions& options) {
  Created out;
  const FlatMesh flat = flatten(model);
  rigging::RiggerResult made = rigging::Rigger::create(flat.input(), progress, options);
  out.error = made.error;
  out.cancelled = made.cancelled;
  if (made.ok()) out.rigger.reset(new ModelRigger(std::move(made.rigger)));
  return out;
}

rigging::RigResult ModelRigger::rig(scene::Model& model, int handles,
                                    const rigging::Progress& progress) const {
  rigging::RigResult result = rigger_->rig(handles, progress);
  if (result.ok()) apply_rig(result.rig, model);
  return result;
}

}  // namespace posable::editor
