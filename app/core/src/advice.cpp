#include "advice.h"

#include <cmath>

namespace posable::app {

std::string rig_advice(const editor::RigStatus& status) {
  using editor::RigPhase;
  if (status.phase == RigPhase::Failed) {
    return status.message.empty() ? "This model could not be rigged." : status.message;
  }
  if (status.phase == RigPhase::Cancelled) return "Rigging stopped; the last rig stays.";
  if (status.phase != RigPhase::Ready) return {};
  const rigging::RigReport& r = status.report;
  std::string advice = status.message.empty() ? std::string() : status.message + " ";
  if (r.requested_handles > 0 && r.handles != r.requested_handles) {
    advice = "This model takes " + std::to_string(r.handles) + " handles" +
             (r.handles < r.requested_handles ? " at most" : " at least") + ". ";
  }
  if (r.weights.unseen_vertices > 0 && status.welded_vertices > 0) {
    const double share = 100.0 * r.weights.unseen_vertices / status.welded_vertices;
    if (share >= 0.5) {
      advice += "About " + std::to_string(static_cast<int>(std::lround(share))) +
                "% of the surface is hard to reach from its bones and follows the nearest one";
      advice += r.handles < 100 ? "; more handles may help." : ".";
    }
  }
  if (r.weights.mean_dropped > 0.01) {
    advice += (advice.empty() ? "" : " ") +
              std::string(
                  "Some areas blend many bones and may crease when bent; fewer handles "
                  "bend more smoothly.");
  }
  return advice;
}

}  // namespace posable::app
