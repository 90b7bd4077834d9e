// A camera calibration (OpenCV's YAML layout, read with FileStorage).

#include <ar/marker_source.h>

#include "fuzz_target.h"

POSABLE_FUZZ_TARGET(calibration) {
  const auto file = posable::fuzz::write_input("calibration.yml", data, size);
  (void)posable::ar::read_calibration(file);
  return 0;
}
