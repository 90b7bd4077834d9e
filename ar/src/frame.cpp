#include <ar/frame.h>

namespace posable::ar {

const char* to_string(TrackingState state) {
  switch (state) {
    case TrackingState::Normal:
      return "normal";
    case TrackingState::Limited:
      return "limited";
    case TrackingState::NotAvailable:
      return "not_available";
  }
  return "unknown";
}

const char* to_string(TrackingReason reason) {
  switch (reason) {
    case TrackingReason::None:
      return "none";
    case TrackingReason::Initializing:
      return "initializing";
    case TrackingReason::ExcessiveMotion:
      return "excessive_motion";
    case TrackingReason::InsufficientFeatures:
      return "insufficient_features";
    case TrackingReason::Relocalizing:
      return "relocalizing";
  }
  return "unknown";
}

}  // namespace posable::ar
