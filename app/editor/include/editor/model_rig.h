#pragma once
// Rigging a scene::Model: the one place where the model's GLM data meets rigging's Eigen data.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <rigging/rig.h>
#include <scene/model.h>

namespace posable::editor {

/// Every mesh of a model as one triangle list, in the order of Model::meshes.
struct FlatMesh {
  std::vector<float> positions;          // 3 per vertex
  std::vector<std::uint32_t> triangles;  // 3 per triangle, indices into positions
  [[nodiscard]] rigging::RigInput input() const { return {positions, triangles}; }
};

FlatMesh flatten(const scene::Model& model);

/// Gives the model the rig's skeleton (joints named joint_0…, radii for handles) and each mesh its
/// slice of the rig's skin (the second set of 4 influences only on meshes that use it).
/// Precondition: the rig was made from flatten(model).
void apply_rig(const rigging::Rig& rig, scene::Model& model);

/// The per-model rigging state for a model: build once (on a worker thread), rig at any handle
/// count after. Thread: as rigging::Rigger.
class ModelRigger {
 public:
  struct Created {
    std::unique_ptr<ModelRigger> rigger;  // null on failure or cancel
    std::string error;
    bool cancelled = false;
  };
  static Created create(const scene::Model& model, const rigging::Progress& progress = {},
                        const rigging::RiggerOptions& options = {});

  [[nodiscard]] const rigging::Rigger& rigger() const { return *rigger_; }

  /// Rigs `model` (the one it was created from) in place at `handles`; returns the report, or an
  /// error in `error`. The model is left untouched on failure or cancel.
  rigging::RigResult rig(scene::Model& model, int handles,
                         const rigging::Progress& progress = {}) const;

 private:
  explicit ModelRigger(std::unique_ptr<rigging::Rigger> rigger) : rigger_(std::move(rigger)) {}
  std::unique_ptr<rigging::Rigger> rigger_;
};

}  // namespace posable::editor
