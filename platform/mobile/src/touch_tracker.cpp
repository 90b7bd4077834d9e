#include <mobile/touch_tracker.h>

#include <algorithm>

namespace posable::mobile {

using posing::TouchEvent;
using posing::TouchPhase;

TouchTracker::Finger* TouchTracker::find(std::uint64_t key) {
  const auto it =
      std::find_if(fingers_.begin(), fingers_.end(), [&](const Finger& f) { return f.key == key; });
  return it == fingers_.end() ? nullptr : &*it;
}

void TouchTracker::began(std::uint64_t key, glm::vec2 position, float radius, double time,
                         std::vector<TouchEvent>& out) {
  if (find(key) != nullptr) cancelled(key, time, out);
  const Finger finger{key, next_id_++, position, radius};
  fingers_.push_back(finger);
  out.push_back({finger.id, TouchPhase::Began, position, time, radius});
}

void TouchTracker::moved(std::uint64_t key, glm::vec2 position, float radius, double time,
                         std::vector<TouchEvent>& out) {
  Finger* finger = find(key);
  if (finger == nullptr) {
    began(key, position, radius, time, out);
    return;
  }
  if (finger->position == position && finger->radius == radius) return;
  finger->position = position;
  finger->radius = radius;
  out.push_back({finger->id, TouchPhase::Moved, position, time, radius});
}

void TouchTracker::ended(std::uint64_t key, glm::vec2 position, float radius, double time,
                         std::vector<TouchEvent>& out) {
  Finger* finger = find(key);
  if (finger == nullptr) return;
  out.push_back({finger->id, TouchPhase::Ended, position, time, radius});
  fingers_.erase(fingers_.begin() + (finger - fingers_.data()));
}

void TouchTracker::cancelled(std::uint64_t key, double time, std::vector<TouchEvent>& out) {
  Finger* finger = find(key);
  if (finger == nullptr) return;
  out.push_back({finger->id, TouchPhase::Cancelled, finger->position, time, finger->radius});
  fingers_.erase(fingers_.begin() + (finger - fingers_.data()));
}

void TouchTracker::cancel_all(double time, std::vector<TouchEvent>& out) {
  for (const Finger& finger : fingers_) {
    out.push_back({finger.id, TouchPhase::Cancelled, finger.position, time, finger.radius});
  }
  fingers_.clear();
}

}  // namespace posable::mobile
