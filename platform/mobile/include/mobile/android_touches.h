#pragma once
// Android's motion events (AInputEvent of type AINPUT_EVENT_TYPE_MOTION) as the core's touch
// events. The shell copies each event into an AndroidMotion, the rest happens here: which pointer
// an action is about, ids that stay unique per finger, the contact radius, the clock.
//
// Thread: not thread-safe; the thread that calls App::touch (the glue's thread).

#include <mobile/touch_tracker.h>
#include <posing/touch.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace posable::mobile {

/// AMotionEvent_getAction's masked values (AMOTION_EVENT_ACTION_*).
enum class AndroidMotionAction : std::int32_t {
  Down = 0,
  Up = 1,
  Move = 2,
  Cancel = 3,
  Outside = 4,
  PointerDown = 5,
  PointerUp = 6,
  HoverMove = 7,
  Scroll = 8,
  HoverEnter = 9,
  HoverExit = 10,
};

struct AndroidPointer {
  std::int32_t id = 0;       // AMotionEvent_getPointerId
  glm::vec2 position{0.0f};  // AMotionEvent_getX / getY: window pixels, origin top left
  float touch_major = 0.0f;  // AMotionEvent_getTouchMajor: the contact's long axis, pixels
};

struct AndroidMotion {
  std::int32_t action = 0;         // AMotionEvent_getAction as it is: masked action + pointer index
  std::int64_t event_time_ns = 0;  // AMotionEvent_getEventTime (CLOCK_MONOTONIC)
  std::vector<AndroidPointer> pointers;  // every pointer of the event, in its index order
};

/// The action without its pointer index (AMOTION_EVENT_ACTION_MASK).
AndroidMotionAction masked_action(std::int32_t action);
/// The index of the pointer a POINTER_DOWN / POINTER_UP is about
/// (AMOTION_EVENT_ACTION_POINTER_INDEX_MASK, _SHIFT).
int action_pointer_index(std::int32_t action);

class AndroidTouches {
 public:
  /// `view_scale`: view pixels per window pixel (1 unless the shell shrinks the window's buffers).
  explicit AndroidTouches(float view_scale = 1.0f) : view_scale_(view_scale) {}

  /// Appends the touch events of one motion event. Returns false for events that are not
  /// finger input (hover, scroll, outside): the shell leaves them to the system.
  bool convert(const AndroidMotion& motion, std::vector<posing::TouchEvent>& out);
  /// The activity pauses or the window goes: every finger down is cancelled.
  void cancel_all(double time, std::vector<posing::TouchEvent>& out) {
    tracker_.cancel_all(time, out);
  }
  [[nodiscard]] std::size_t down() const { return tracker_.down(); }

 private:
  TouchTracker tracker_;
  float view_scale_ = 1.0f;
};

}  // namespace posable::mobile
