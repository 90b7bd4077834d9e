// A recorded session's description (session.json), as replay opens it.

#include <ar/session.h>

#include "fuzz_target.h"

POSABLE_FUZZ_TARGET(session_json) {
  const auto file = posable::fuzz::write_input("session.json", data, size);
  (void)posable::ar::read_session_description(file.parent_path());
  return 0;
}
