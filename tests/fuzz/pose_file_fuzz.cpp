// A session's pose file (`timestamp tx ty tz qx qy qz qw` lines), in each pair of axes; the first
// byte picks them.

#include <ar/session.h>

#include "fuzz_target.h"

POSABLE_FUZZ_TARGET(pose_file) {
  using namespace posable::ar;
  if (size == 0) return 0;
  const CameraAxes axes = (data[0] & 1) != 0 ? CameraAxes::OpenCv : CameraAxes::Gl;
  const WorldAxes world = (data[0] & 2) != 0 ? WorldAxes::ZUp : WorldAxes::YUp;
  const auto file = posable::fuzz::write_input("poses.txt", data + 1, size - 1);
  (void)read_pose_file(file, axes, world);
  return 0;
}
