#include <ar/conventions.h>
#include <ar/pose_track.h>

#include <algorithm>
#include <cassert>
#include <glm/gtc/quaternion.hpp>

namespace posable::ar {

glm::dmat4 interpolate_pose(const glm::dmat4& a, const glm::dmat4& b, double t) {
  glm::dquat qa = rotation_of(a);
  glm::dquat qb = rotation_of(b);
  if (glm::dot(qa, qb) < 0.0) qb = -qb;  // the shorter arc
  const glm::dquat q = glm::slerp(qa, qb, t);
  const glm::dvec3 p = glm::mix(translation_of(a), translation_of(b), t);
  return pose_from(p, q);
}

PoseTrack::PoseTrack(std::vector<TimedPose> poses, double max_gap, double tolerance)
    : poses_(std::move(poses)), max_gap_(max_gap), tolerance_(tolerance) {
  assert(std::is_sorted(poses_.begin(), poses_.end(),
                        [](const auto& x, const auto& y) { return x.timestamp < y.timestamp; }));
}

std::optional<glm::dmat4> PoseTrack::sample(double time) const {
  if (poses_.empty()) return std::nullopt;
  const auto after = std::lower_bound(poses_.begin(), poses_.end(), time,
                                      [](const TimedPose& p, double t) { return p.timestamp < t; });
  // An exact sample on either side wins, whatever the gaps around it.
  if (after != poses_.end() && after->timestamp - time <= tolerance_) return after->camera_to_world;
  if (after != poses_.begin() && time - std::prev(after)->timestamp <= tolerance_) {
    return std::prev(after)->camera_to_world;
  }
  if (after == poses_.end() || after == poses_.begin()) return std::nullopt;
  const TimedPose& a = *std::prev(after);
  const TimedPose& b = *after;
  if (b.timestamp - a.timestamp > max_gap_) return std::nullopt;
  const double t = (time - a.timestamp) / (b.timestamp - a.timestamp);
  return interpolate_pose(a.camera_to_world, b.camera_to_world, t);
}

}  // namespace posable::ar
