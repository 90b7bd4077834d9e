#include <simulator/config.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace posable::simulator {
namespace fs = std::filesystem;

namespace {

bool parse_int(const std::string& s, int& out) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  out = std::atoi(s.c_str());
  return true;
}

}  // namespace

const char* usage() {
  return "usage: posable [MODEL] [--session DIR | --no-session]\n"
         "               [--marker VIDEO|CAMERA_INDEX --calibration FILE --board FILE"
         " [--dictionary NAME]]\n"
         "               [--handles N] [--state DIR] [--resume] [--size WxH] [--phone]\n"
         "               [--headless --frames N [--script FILE] --out DIR [--ui]]"
         " [--screenshot FILE]\n"
         "\n"
         "Poses MODEL (default: the bundled T-rex) over a replayed AR session (default: the\n"
         "bundled one) or a live marker board. --headless runs the same frame loop offscreen,\n"
         "applies a gesture script and writes frames to DIR (with the panel when --ui);\n"
         "--screenshot writes the last frame. --phone lays the panel out as on a phone.\n";
}

std::string asset_dir() { return POSABLE_ASSET_DIR; }

std::string default_model() { return asset_dir() + "/models/trex.glb"; }

std::string default_session() {
  std::error_code ec;
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(fs::path(asset_dir()) / "sessions", ec)) {
    if (fs::is_regular_file(entry.path() / "session.json", ec)) found.push_back(entry.path());
  }
  if (found.empty()) return {};
  std::sort(found.begin(), found.end());
  return found.front().string();
}

std::string default_state_dir() {
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg != nullptr && *xdg != '\0') {
    return (fs::path(xdg) / "posable").string();
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return (fs::path(home) / ".local" / "state" / "posable").string();
  }
  return (fs::temp_directory_path() / "posable").string();
}

std::string parse_command_line(int argc, const char* const* argv, Config& config) {
  Config c;
  bool session_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    std::string value;
    auto next = [&](const char* name) -> std::string {
      if (i + 1 >= argc) return std::string(name) + " needs a value";
      value = argv[++i];
      return {};
    };
    std::string problem;
    if (arg == "--session") {
      problem = next("--session");
      c.session = value;
      session_given = true;
    } else if (arg == "--no-session") {
      c.no_session = true;
    } else if (arg == "--marker") {
      problem = next("--marker");
      c.marker = value;
    } else if (arg == "--calibration") {
      problem = next("--calibration");
      c.calibration = value;
    } else if (arg == "--board") {
      problem = next("--board");
      c.board = value;
    } else if (arg == "--dictionary") {
      problem = next("--dictionary");
      c.dictionary = value;
    } else if (arg == "--handles") {
      problem = next("--handles");
      if (problem.empty() && (!parse_int(value, c.handles) || c.handles < 1)) {
        problem = "--handles needs a positive whole number, not '" + value + "'";
      }
    } else if (arg == "--state") {
      problem = next("--state");
      c.state_dir = value;
    } else if (arg == "--resume") {
      c.resume = true;
    } else if (arg == "--size") {
      problem = next("--size");
      const auto x = value.find('x');
      if (problem.empty() && (x == std::string::npos || !parse_int(value.substr(0, x), c.size.x) ||
                              !parse_int(value.substr(x + 1), c.size.y) || c.size.x < 16 ||
                              c.size.y < 16 || c.size.x > 8192 || c.size.y > 8192)) {
        problem = "--size needs WIDTHxHEIGHT between 16 and 8192, not '" + value + "'";
      }
    } else if (arg == "--headless") {
      c.headless = true;
    } else if (arg == "--frames") {
      problem = next("--frames");
      if (problem.empty() && (!parse_int(value, c.frames) || c.frames < 1)) {
        problem = "--frames needs a positive whole number, not '" + value + "'";
      }
    } else if (arg == "--script") {
      problem = next("--script");
      c.script = value;
    } else if (arg == "--out") {
      problem = next("--out");
      c.out = value;
    } else if (arg == "--screenshot") {
      problem = next("--screenshot");
      c.screenshot = value;
    } else if (arg == "--no-frames") {
      c.save_frames = false;
    } else if (arg == "--ui") {
      c.ui = true;
    } else if (arg == "--phone") {
      c.phone = true;
    } else if (arg == "--help" || arg == "-h") {
      return usage();
    } else if (!arg.empty() && arg[0] != '-' && c.model.empty()) {
      c.model = arg;
    } else {
      problem = "unknown argument '" + arg + "'";
    }
    if (!problem.empty()) return "posable: " + problem + "\n" + usage();
  }
  if (!c.marker.empty() && (c.calibration.empty() || c.board.empty())) {
    return std::string("posable: --marker needs --calibration and --board\n") + usage();
  }
  if (!c.marker.empty() && session_given) {
    return std::string("posable: give either --session or --marker, not both\n") + usage();
  }
  if (c.headless && c.frames < 1) {
    return std::string("posable: --headless needs --frames N\n") + usage();
  }
  if (c.headless && c.out.empty() && c.screenshot.empty()) {
    return std::string("posable: --headless needs --out DIR or --screenshot FILE\n") + usage();
  }
  if (c.model.empty()) c.model = default_model();
  if (!session_given && c.marker.empty() && !c.no_session) c.session = default_session();
  if (c.state_dir.empty()) c.state_dir = c.headless && !c.out.empty() ? c.out : default_state_dir();
  config = c;
  return {};
}

}  // namespace posable::simulator
