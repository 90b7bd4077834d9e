#pragma once
// Touch input as the platform layer delivers it: one event per finger and phase, positions in
// view pixels (origin top left, +y down, the same pixels as camera::DisplayTransform::view_size),
// so that touch targets can be sized in millimetres through camera::Camera::pixels_per_mm.

#include <cstdint>

#include <glm/glm.hpp>

namespace posable::posing {

enum class TouchPhase {
  Began,      // a finger touched the view
  Moved,      // it moved while down
  Ended,      // it lifted
  Cancelled,  // the system took the touch away (an alert, a system gesture): undo its effect
};

struct TouchEvent {
  std::int64_t id = 0;  // stable for one finger from Began to Ended/Cancelled
  TouchPhase phase = TouchPhase::Began;
  glm::vec2 position{0.0f};  // view pixels
  double time = 0.0;         // seconds, monotonic; kept for the caller, posing orders by arrival
  /// Radius of the finger's contact, view pixels, as the phone measures it (Android's touch
  /// major / 2, UITouch.majorRadius); 0 when unknown (the mouse, scripts).
  float radius = 0.0f;
};

}  // namespace posable::posing
