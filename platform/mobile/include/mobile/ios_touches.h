#pragma once
// UIKit's touches as the core's touch events. The view controller's touchesBegan / Moved / Ended /
// Cancelled copy each UITouch into an IosTouch; here they become view pixels (points times the
// view's contentScaleFactor), a contact radius (majorRadius) and an id per finger.
//
// Thread: not thread-safe; the main thread, which is the GL thread on iOS.

#include <mobile/touch_tracker.h>
#include <posing/touch.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace posable::mobile {

/// UITouchPhase's values.
enum class IosTouchPhase : std::int32_t {
  Began = 0,
  Moved = 1,
  Stationary = 2,
  Ended = 3,
  Cancelled = 4,
  RegionEntered = 5,  // pointer (trackpad) hover phases: not fingers
  RegionMoved = 6,
  RegionExited = 7,
};

struct IosTouch {
  std::uint64_t key = 0;  // the UITouch's address: the same object for one finger
  IosTouchPhase phase = IosTouchPhase::Began;
  glm::vec2 location{0.0f};   // locationInView:, points, origin top left
  float major_radius = 0.0f;  // majorRadius, points
  double timestamp = 0.0;     // seconds since boot (UITouch.timestamp)
};

class IosTouches {
 public:
  /// Appends the touch events of one UITouch. `scale` is the view's contentScaleFactor (view
  /// pixels per point), set to the screen's nativeScale by the shell.
  void convert(const IosTouch& touch, float scale, std::vector<posing::TouchEvent>& out);
  void cancel_all(double time, std::vector<posing::TouchEvent>& out) {
    tracker_.cancel_all(time, out);
  }
  [[nodiscard]] std::size_t down() const { return tracker_.down(); }

 private:
  TouchTracker tracker_;
};

}  // namespace posable::mobile
