// The saved editing state (session.json in the app's state folder), as --resume reads it.

#include <editor/session_file.h>

#include <string>

#include "fuzz_target.h"

POSABLE_FUZZ_TARGET(session_state) {
  posable::editor::SessionState state;
  std::string error;
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)posable::editor::session_from_json(text, state, error);
  return 0;
}
