#pragma once
// Timed camera poses and their interpolation to frame times (translation linear, rotation slerp).

#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace posable::ar {

/// Interpolates two rigid poses: translation linearly, rotation by slerp along the shorter arc.
/// t = 0 gives a, t = 1 gives b. Thread-safe.
glm::dmat4 interpolate_pose(const glm::dmat4& a, const glm::dmat4& b, double t);

struct TimedPose {
  double timestamp = 0.0;  // seconds
  glm::dmat4 camera_to_world{1.0};
};

/// Poses sorted by time. sample() gives the pose at a frame time when the track covers it: an
/// exact sample (within `tolerance`), or the slerp between neighbours no more than `max_gap`
/// apart. A time between samples further apart, or outside the track, has no pose: the frame is a
/// tracking-lost frame. Read-only use is thread-safe.
class PoseTrack {
 public:
  PoseTrack() = default;
  /// Precondition: timestamps strictly increasing.
  PoseTrack(std::vector<TimedPose> poses, double max_gap, double tolerance = 1e-4);

  [[nodiscard]] std::optional<glm::dmat4> sample(double time) const;
  [[nodiscard]] const std::vector<TimedPose>& poses() const { return poses_; }
  [[nodiscard]] bool empty() const { return poses_.empty(); }
  [[nodiscard]] double max_gap() const { return max_gap_; }

 private:
  std::vector<TimedPose> poses_;
  double max_gap_ = 0.0;
  double tolerance_ = 1e-4;
};

}  // namespace posable::ar
