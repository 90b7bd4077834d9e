#pragma once
// Undo and redo of whole poses. Each step stores the pose as it was before an edit, so undo gives
// back exactly (bit for bit) what was there. Poses are small (32 bytes a joint), so snapshots are
// simpler and safer than inverse operations. Not thread-safe: owned by one thread.

#include <cstddef>
#include <vector>

#include <scene/pose.h>

namespace posable::posing {

class PoseHistory {
 public:
  /// Keeps at most `capacity` undo steps (at least 1); the oldest fall off.
  explicit PoseHistory(std::size_t capacity = 256);

  /// Records an edit that turned `before` into the current pose; clears redo.
  void record(scene::Pose before);

  /// Swaps `current` for the pose before the last edit; false (and `current` unchanged) when
  /// there is nothing to undo.
  bool undo(scene::Pose& current);

  /// Reapplies the last undone edit; false when there is nothing to redo.
  bool redo(scene::Pose& current);

  void clear();
  [[nodiscard]] bool can_undo() const { return !undo_.empty(); }
  [[nodiscard]] bool can_redo() const { return !redo_.empty(); }
  [[nodiscard]] std::size_t undo_count() const { return undo_.size(); }
  [[nodiscard]] std::size_t redo_count() const { return redo_.size(); }

 private:
  std::size_t capacity_;
  std::vector<scene::Pose> undo_;  // oldest first
  std::vector<scene::Pose> redo_;  // most recently undone last
};

}  // namespace posable::posing
