#include <mobile/ios_touches.h>

namespace posable::mobile {

void IosTouches::convert(const IosTouch& touch, float scale, std::vector<posing::TouchEvent>& out) {
  const glm::vec2 position = touch.location * scale;
  const float radius = touch.major_radius * scale;
  switch (touch.phase) {
    case IosTouchPhase::Began:
      tracker_.began(touch.key, position, radius, touch.timestamp, out);
      return;
    case IosTouchPhase::Moved:
    case IosTouchPhase::Stationary:
      tracker_.moved(touch.key, position, radius, touch.timestamp, out);
      return;
    case IosTouchPhase::Ended:
      tracker_.ended(touch.key, position, radius, touch.timestamp, out);
      return;
    case IosTouchPhase::Cancelled:
      tracker_.cancelled(touch.key, touch.timestamp, out);
      return;
    case IosTouchPhase::RegionEntered:
    case IosTouchPhase::RegionMoved:
    case IosTouchPhase::RegionExited:
      return;
  }
}

}  // namespace posable::mobile
