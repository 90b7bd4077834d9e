#include <posing/pose_history.h>

#include <algorithm>
#include <utility>

namespace posable::posing {

PoseHistory::PoseHistory(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

void PoseHistory::record(scene::Pose before) {
  if (undo_.size() == capacity_) undo_.erase(undo_.begin());
  undo_.push_back(std::move(before));
  redo_.clear();
}

bool PoseHistory::undo(scene::Pose& current) {
  if (undo_.empty()) return false;
  redo_.push_back(std::move(current));
  current = std::move(undo_.back());
  undo_.pop_back();
  return true;
}

bool PoseHistory::redo(scene::Pose& current) {
  if (redo_.empty()) return false;
  undo_.push_back(std::move(current));
  current = std::move(redo_.back());
  redo_.pop_back();
  return true;
}

void PoseHistory::clear() {
  undo_.clear();
  redo_.clear();
}

}  // namespace posable::posing
