#include <posing/placement_gesture.h>

#include <cmath>

namespace posable::posing {
namespace {

// The angle of the line a->b, counter-clockwise as seen on a screen whose y points down.
float screen_angle(glm::vec2 a, glm::vec2 b) { return std::atan2(-(b.y - a.y), b.x - a.x); }

}  // namespace

PlacementChange PlacementGesture::restart() {
  for (int i = 0; i < fingers_; ++i) finger_[i].start = finger_[i].now;
  PlacementChange change;
  change.kind = fingers_ > 0 ? PlacementChange::Kind::Start : PlacementChange::Kind::End;
  return change;
}

PlacementChange PlacementGesture::current() const {
  PlacementChange change;
  if (fingers_ == 1) {
    change.kind = PlacementChange::Kind::Drag;
    change.from = finger_[0].start;
    change.to = finger_[0].now;
  } else if (fingers_ == 2) {
    change.kind = PlacementChange::Kind::Pinch;
    const float start = glm::length(finger_[1].start - finger_[0].start);
    const float now = glm::length(finger_[1].now - finger_[0].now);
    change.scale = start > 1.0f && now > 0.0f ? now / start : 1.0f;
    float turn = screen_angle(finger_[0].now, finger_[1].now) -
                 screen_angle(finger_[0].start, finger_[1].start);
    const float pi = 3.14159265358979f;
    while (turn > pi) turn -= 2.0f * pi;
    while (turn < -pi) turn += 2.0f * pi;
    change.turn = turn;
  }
  return change;
}

PlacementChange PlacementGesture::touch(const TouchEvent& event) {
  int slot = -1;
  for (int i = 0; i < fingers_; ++i) {
    if (finger_[i].id == event.id) slot = i;
  }
  switch (event.phase) {
    case TouchPhase::Began:
      if (fingers_ == 0) cancelled_ = false;
      if (slot >= 0 || fingers_ == 2) return {};  // a third finger does nothing
      finger_[fingers_++] = {event.id, event.position, event.position};
      return restart();
    case TouchPhase::Moved:
      if (slot < 0 || cancelled_) return {};
      finger_[slot].now = event.position;
      return current();
    case TouchPhase::Ended:
    case TouchPhase::Cancelled: {
      if (slot < 0) return {};
      if (slot == 0 && fingers_ == 2) finger_[0] = finger_[1];
      --fingers_;
      if (event.phase == TouchPhase::Cancelled || cancelled_) {
        const bool first = !cancelled_;
        cancelled_ = true;
        PlacementChange change;
        if (first) change.kind = PlacementChange::Kind::Cancel;
        return change;
      }
      return restart();
    }
  }
  return {};
}

}  // namespace posable::posing
