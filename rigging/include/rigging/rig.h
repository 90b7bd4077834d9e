#pragma once
// The whole rigging pipeline for one model: preparation and the sphere-mesh collapse history are
// built once (Rigger::create), then a rig at any handle count comes out of Rigger::rig quickly
// enough to follow a slider. Inputs and outputs are in the model's own coordinates.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <rigging/progress.h>
#include <rigging/report.h>

namespace posable::rigging {

/// Plain triangle soup or indexed mesh: 3 floats per vertex, 3 indices per triangle. Vertices
/// of several meshes may be concatenated; seams and duplicates are welded.
struct RigInput {
  std::span<const float> positions;
  std::span<const std::uint32_t> triangles;
};

/// A rig: a forest of joints (parents before children) and a skin of up to 8 influences on every
/// input vertex, in the input's coordinates.
struct Rig {
  std::vector<int> parent;                           // -1 for roots
  std::vector<Eigen::Vector3d> position;             // joint rest positions (sphere centres)
  std::vector<double> radius;                        // sphere radii
  std::vector<std::array<std::uint16_t, 8>> joints;  // per input vertex; unused: joint 0
  std::vector<std::array<float, 8>> weights;         // per input vertex, sum 1, largest first
  RigReport report;
};

struct RigResult {
  Rig rig;
  std::string error;  // empty on success
  bool cancelled = false;
  [[nodiscard]] bool ok() const { return error.empty() && !cancelled; }
};

class Rigger;

struct RiggerOptions {
  /// Threads for creating and rigging (0: one per hardware thread). Rigs are the same, bit for
  /// bit, for any count.
  int threads = 0;
};

struct RiggerResult {
  std::unique_ptr<Rigger> rigger;  // null on failure
  std::string error;
  bool cancelled = false;
  [[nodiscard]] bool ok() const { return rigger != nullptr; }
};

/// Per-model rigging state: the prepared mesh, its collapse history and the heat solver's
/// analysis. It copies what it needs from the input, which may go once create() returns.
class Rigger {
 public:
  /// Prepares the mesh (normalize, weld, clean, find parts), records the full collapse history
  /// and analyses the heat equation. Fails with a message on empty, degenerate or non-finite
  /// input, and when memory runs out (nothing is thrown, here or from rig()). Any thread (a
  /// worker, since it takes a while); it starts up to options.threads threads of its own and
  /// calls `progress` on the calling thread only.
  static RiggerResult create(const RigInput& input, const Progress& progress = {},
                             const RiggerOptions& options = {});

  ~Rigger();
  Rigger(const Rigger&) = delete;
  Rigger& operator=(const Rigger&) = delete;

  /// Fewest handles possible (one per group of parts that cannot be joined).
  [[nodiscard]] int min_handles() const;
  /// Most handles possible (the number of welded vertices).
  [[nodiscard]] int max_handles() const;
  /// What preparation and the collapse history found, with their times.
  [[nodiscard]] const PreparationReport& preparation() const;

  /// Rigs at `handles` joints (clamped to [min_handles, max_handles], the report says so).
  /// Any thread, and from several at once: calls share the heat solver's factorization
  /// workspace, so they run one at a time (each using the Rigger's threads). `progress` is
  /// called on the calling thread only. The Rigger's logical state does not change.
  RigResult rig(int handles, const Progress& progress = {}) const;

  struct State;

 private:
  explicit Rigger(std::unique_ptr<State> state);
  static RiggerResult create_unguarded(const RigInput& input, const Progress& progress,
                                       const RiggerOptions& options);
  [[nodiscard]] RigResult rig_unguarded(int handles, const Progress& progress) const;
  std::unique_ptr<State> state_;
};

}  // namespace posable::rigging
