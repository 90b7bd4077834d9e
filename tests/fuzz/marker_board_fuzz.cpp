// A printed marker board's description (ArUco's YAML layout, read with OpenCV's FileStorage). The
// first byte picks the dictionary (OpenCV's predefined ones are numbered 0 to 16).

#include <ar/marker_source.h>

#include "fuzz_target.h"

POSABLE_FUZZ_TARGET(marker_board) {
  if (size == 0) return 0;
  const auto file = posable::fuzz::write_input("board.yml", data + 1, size - 1);
  (void)posable::ar::read_marker_board(file, data[0] % 17);
  return 0;
}
