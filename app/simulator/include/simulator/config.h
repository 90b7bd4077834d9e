#pragma once
// What the simulator was asked to do, from its command line:
//
//   posable [MODEL] [--session DIR | --no-session] [--marker VIDEO|CAMERA_INDEX
//           --calibration FILE --board FILE [--dictionary NAME]] [--handles N]
//           [--state DIR] [--resume] [--size WxH] [--phone]
//           [--headless --frames N [--script FILE] --out DIR [--ui]] [--screenshot FILE]
//
// Thread-safe: pure functions.

#include <string>

#include <glm/glm.hpp>

namespace posable::simulator {

struct Config {
  std::string model;        // default: the bundled assets/models/trex.glb
  std::string session;      // replayed session folder; default: the bundled one when present
  bool no_session = false;  // a still, synthetic camera over a ground plane instead
  std::string marker;       // a video file or a camera index for live marker tracking
  std::string calibration;  // with marker
  std::string board;        // with marker
  std::string dictionary = "DICT_ARUCO_ORIGINAL";
  int handles = 24;
  std::string state_dir;  // the autosaved session's folder; default: $XDG_STATE_HOME/posable
  bool resume = false;    // restore state_file instead of starting afresh
  glm::ivec2 size{1280, 720};
  bool headless = false;    // offscreen through EGL, no window
  int frames = 0;           // frames to run; 0 runs until the window closes (windowed only)
  std::string script;       // gesture script (simulator/script.h)
  std::string out;          // headless: where frames, frames.json and the state go
  std::string screenshot;   // write the last frame here as PNG
  bool save_frames = true;  // headless: write every frame to out/frame_NNNN.png
  bool ui = false;          // headless: draw the panel too (windowed runs always do)
  bool phone = false;       // lay the panel out as on a phone: its density and safe areas
};

/// Where bundled assets live (the source tree's assets/), and the defaults chosen from them.
std::string asset_dir();
std::string default_model();
/// The bundled session folder (assets/sessions/*/session.json, the first by name), or "".
std::string default_session();
/// $XDG_STATE_HOME/posable, else ~/.local/state/posable.
std::string default_state_dir();

/// Parses argv. Returns "" on success; otherwise the problem followed by the usage text.
/// Defaults are filled in for what was not given.
std::string parse_command_line(int argc, const char* const* argv, Config& config);

/// The usage text.
const char* usage();

}  // namespace posable::simulator
