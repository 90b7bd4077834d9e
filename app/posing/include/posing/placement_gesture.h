#pragma once
// Placing the whole model by hand, as AR apps do: one finger drags it over the ground, two
// fingers pinch to scale it and twist to turn it about its up axis. This turns the finger events
// into those changes, relative to where the gesture (or its latest change of finger count)
// began, so nothing drifts however many events arrive; the caller finds the ground under a
// finger and applies the changes to the model's placement.
//
// Thread: the app's frame thread; events in order. Nothing here locks, blocks or throws.

#include <posing/touch.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>

namespace posable::posing {

struct PlacementChange {
  enum class Kind {
    None,    // nothing to apply
    Start,   // a new stretch began: take the current placement as its start
    Drag,    // one finger: move by the ground offset between `from` and `to`
    Pinch,   // two fingers: `scale` and `turn` relative to the stretch's start
    End,     // the last finger lifted: the placement is final
    Cancel,  // the system took the touches: put back the placement the gesture began with
  };
  Kind kind = Kind::None;
  glm::vec2 from{0.0f};  // Drag: view pixels of the finger at the stretch's start, and now
  glm::vec2 to{0.0f};
  float scale = 1.0f;  // Pinch: ratio of the fingers' distance to its start
  float turn = 0.0f;   // Pinch: radians the line between the fingers turned, counter-clockwise
                       // as seen on the screen
};

class PlacementGesture {
 public:
  /// The change an event asks for. A finger count change returns Start: the caller re-reads the
  /// placement as the new stretch's start before the next change.
  PlacementChange touch(const TouchEvent& event);

  /// A finger is down.
  [[nodiscard]] bool active() const { return fingers_ > 0; }

 private:
  struct Finger {
    std::int64_t id = -1;
    glm::vec2 start{0.0f};
    glm::vec2 now{0.0f};
  };
  PlacementChange restart();
  [[nodiscard]] PlacementChange current() const;

  Finger finger_[2];
  int fingers_ = 0;
  bool cancelled_ = false;
};

}  // namespace posable::posing
