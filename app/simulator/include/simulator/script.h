#pragma once
// Gesture scripts for the headless simulator: one line per touch event or app command, at a frame
// number. Commands are the app core's (app/command.h), by their names:
//
//   # comment
//   FRAME down|move|up|cancel ID X Y   a touch event, X and Y in view pixels
//   FRAME mode translate|rotate
//   FRAME handles N
//   FRAME cancel-rig | undo | redo | reset | commit
//   FRAME play | pause | step
//   FRAME seek SECONDS
//   FRAME place X Y                     stand the model on the plane under (X, Y)
//   FRAME placing on|off                one finger places the model, two scale and turn it
//   FRAME size METRES                   the model's largest side
//   FRAME turn DEGREES                  about the world's up, counter-clockwise from above
//   FRAME open PATH
//   FRAME export PATH [baked]
//   FRAME screenshot PATH [noui]
//   FRAME view colours|bones|heat
//   FRAME show-handles on|off
//
// Lines run in file order before frame FRAME is drawn. Thread-safe: pure functions.

#include <optional>
#include <string>
#include <vector>

#include <app/command.h>
#include <posing/touch.h>

namespace posable::simulator {

struct ScriptLine {
  int frame = 0;
  int line = 0;
  std::optional<posing::TouchEvent> touch;  // a touch event, or else `command`
  app::Command command;
};

/// Parses a script. Returns "" or "FILE:LINE: problem"; `lines` is sorted by frame (stable).
std::string read_script(const std::string& path, std::vector<ScriptLine>& lines);
std::string parse_script(const std::string& text, const std::string& name,
                         std::vector<ScriptLine>& lines);

}  // namespace posable::simulator
