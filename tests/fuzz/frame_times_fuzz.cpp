// A session's frame-time file (`timestamp` or `timestamp filename` lines, as TUM's rgb.txt).

#include <ar/session.h>

#include "fuzz_target.h"

POSABLE_FUZZ_TARGET(frame_times) {
  const auto file = posable::fuzz::write_input("times.txt", data, size);
  (void)posable::ar::read_frame_times(file);
  return 0;
}
