// The headless simulator's gesture scripts (touch events and app commands by frame).

#include <simulator/script.h>

#include <string>
#include <vector>

#include "fuzz_target.h"

POSABLE_FUZZ_TARGET(script) {
  std::vector<posable::simulator::ScriptLine> lines;
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)posable::simulator::parse_script(text, "fuzz", lines);
  return 0;
}
