#include <mobile/android_touches.h>

#include <cstddef>

namespace posable::mobile {
namespace {

// AMOTION_EVENT_ACTION_MASK, _POINTER_INDEX_MASK and _POINTER_INDEX_SHIFT of android/input.h.
constexpr std::int32_t action_mask = 0xff;
constexpr std::int32_t pointer_index_mask = 0xff00;
constexpr int pointer_index_shift = 8;

std::uint64_t key_of(const AndroidPointer& pointer) {
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(pointer.id));
}

}  // namespace

AndroidMotionAction masked_action(std::int32_t action) {
  return static_cast<AndroidMotionAction>(action & action_mask);
}

int action_pointer_index(std::int32_t action) {
  return (action & pointer_index_mask) >> pointer_index_shift;
}

bool AndroidTouches::convert(const AndroidMotion& motion, std::vector<posing::TouchEvent>& out) {
  const double time = static_cast<double>(motion.event_time_ns) * 1e-9;
  const auto position = [&](const AndroidPointer& p) { return p.position * view_scale_; };
  // Touch major is a diameter; the core takes a radius.
  const auto radius = [&](const AndroidPointer& p) { return 0.5f * p.touch_major * view_scale_; };
  const auto& pointers = motion.pointers;
  const int index = action_pointer_index(motion.action);
  const bool index_ok = index >= 0 && static_cast<std::size_t>(index) < pointers.size();

  switch (masked_action(motion.action)) {
    case AndroidMotionAction::Down:
      // The first finger of a gesture: anything still down lost its end.
      tracker_.cancel_all(time, out);
      if (!pointers.empty()) {
        const AndroidPointer& p = pointers.front();
        tracker_.began(key_of(p), position(p), radius(p), time, out);
      }
      return true;
    case AndroidMotionAction::PointerDown:
      if (index_ok) {
        const AndroidPointer& p = pointers[static_cast<std::size_t>(index)];
        tracker_.began(key_of(p), position(p), radius(p), time, out);
      }
      return true;
    case AndroidMotionAction::Move:
      for (const AndroidPointer& p : pointers) {
        tracker_.moved(key_of(p), position(p), radius(p), time, out);
      }
      return true;
    case AndroidMotionAction::PointerUp:
      if (index_ok) {
        const AndroidPointer& p = pointers[static_cast<std::size_t>(index)];
        tracker_.ended(key_of(p), position(p), radius(p), time, out);
      }
      return true;
    case AndroidMotionAction::Up:
      // The last finger lifted: it ends, and so does any other the system forgot to lift.
      for (const AndroidPointer& p : pointers) {
        tracker_.ended(key_of(p), position(p), radius(p), time, out);
      }
      tracker_.cancel_all(time, out);
      return true;
    case AndroidMotionAction::Cancel:
      tracker_.cancel_all(time, out);
      return true;
    case AndroidMotionAction::Outside:
    case AndroidMotionAction::HoverMove:
    case AndroidMotionAction::Scroll:
    case AndroidMotionAction::HoverEnter:
    case AndroidMotionAction::HoverExit:
      return false;
  }
  return false;
}

}  // namespace posable::mobile
