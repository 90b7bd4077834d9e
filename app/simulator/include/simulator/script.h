#pragma once
// Gesture scripts for the headless simulator: one command per line, at a frame number.
//
//   # comment
//   FRAME down|move|up|cancel ID X Y   a touch event, X and Y in view pixels
//   FRAME mode translate|rotate
//   FRAME handles N
//   FRAME undo | redo | reset | commit
//   FRAME play | pause | step
//   FRAME seek SECONDS
//   FRAME place X Y                     stand the model on the plane under (X, Y)
//   FRAME export PATH [baked]
//   FRAME screenshot PATH
//
// Commands run in file order before frame FRAME is drawn. Thread-safe: pure functions.

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace posable::simulator {

struct ScriptCommand {
  int frame = 0;
  std::string verb;            // down, move, up, cancel, mode, handles, ...
  std::int64_t id = 0;         // touch events
  glm::vec2 position{0.0f};    // touch events and place
  std::string text;            // mode name, paths
  double number = 0.0;         // handles, seek
  bool flag = false;           // export baked
  int line = 0;
};

/// Parses a script. Returns "" or "FILE:LINE: problem"; `commands` is sorted by frame (stable).
std::string read_script(const std::string& path, std::vector<ScriptCommand>& commands);
std::string parse_script(const std::string& text, const std::string& name,
                         std::vector<ScriptCommand>& commands);

}  // namespace posable::simulator
