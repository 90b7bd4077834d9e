// The whole rig after a mesh has been read: a file that reads fine but is mostly degenerate (the
// overflow in top_four_skin was past the reader) must rig or fail cleanly. The first byte picks
// the format (OBJ, binary or ASCII STL, PLY, OFF), the second the handle count; the rest is the
// file. Meshes are kept small so that each input rigs in milliseconds.

#include <editor/model_rig.h>
#include <scene/import.h>

#include "fuzz_target.h"

POSABLE_FUZZ_TARGET(rig) {
  if (size < 2) return 0;
  static const char* const formats[] = {"mesh.obj", "mesh.stl", "mesh.ply", "mesh.off"};
  const auto file = posable::fuzz::write_input(formats[data[0] % 4], data + 2, size - 2);
  posable::scene::ImportLimits limits = posable::fuzz::fuzz_limits();
  limits.max_vertices = 3000;
  limits.max_triangles = 3000;
  posable::scene::LoadResult loaded = posable::scene::load_model(file.string(), limits);
  if (!loaded.ok()) return 0;
  posable::rigging::RiggerOptions options;
  options.threads = 1;
  auto created = posable::editor::ModelRigger::create(loaded.model, {}, options);
  if (!created.rigger) return 0;
  const int handles = 1 + data[1] % 40;
  const posable::rigging::RigResult rig = created.rigger->rig(loaded.model, handles);
  if (rig.ok()) {
    // A rigged model's skin is whole and refers to its joints.
    const auto joints = loaded.model.skeleton.joints.size();
    for (const posable::scene::Mesh& m : loaded.model.meshes) {
      if (m.joints.size() != m.positions.size() || m.weights.size() != m.positions.size()) {
        __builtin_trap();
      }
      if (!m.joints_1.empty() && !m.has_second_influences()) __builtin_trap();
      for (const auto* set : {&m.joints, &m.joints_1}) {
        for (const auto& j : *set) {
          for (int k = 0; k < 4; ++k) {
            if (j[k] >= joints) __builtin_trap();
          }
        }
      }
    }
  }
  return 0;
}
