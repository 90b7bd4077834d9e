#include <simulator/script.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace posable::simulator {

std::string parse_script(const std::string& text, const std::string& name,
                         std::vector<ScriptCommand>& commands) {
  std::vector<ScriptCommand> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    ScriptCommand c;
    c.line = number;
    if (!(words >> c.frame)) {
      std::string rest;
      if (std::istringstream(line) >> rest) {
        return name + ":" + std::to_string(number) + ": expected a frame number first";
      }
      continue;  // blank
    }
    auto fail = [&](const std::string& why) {
      return name + ":" + std::to_string(number) + ": " + why;
    };
    if (c.frame < 0) return fail("frame numbers start at 0");
    if (!(words >> c.verb)) return fail("expected a command after the frame number");
    const std::string& v = c.verb;
    if (v == "down" || v == "move" || v == "up" || v == "cancel") {
      if (!(words >> c.id >> c.position.x >> c.position.y)) {
        return fail(v + " needs a touch id and a position: ID X Y");
      }
    } else if (v == "mode") {
      if (!(words >> c.text) || (c.text != "translate" && c.text != "rotate")) {
        return fail("mode needs translate or rotate");
      }
    } else if (v == "handles") {
      if (!(words >> c.number) || c.number < 1) return fail("handles needs a positive count");
    } else if (v == "seek") {
      if (!(words >> c.number) || c.number < 0) return fail("seek needs seconds (0 or more)");
    } else if (v == "place") {
      if (!(words >> c.position.x >> c.position.y)) return fail("place needs a position: X Y");
    } else if (v == "export") {
      if (!(words >> c.text)) return fail("export needs a path");
      std::string kind;
      if (words >> kind) {
        if (kind != "baked") return fail("export takes an optional 'baked', not '" + kind + "'");
        c.flag = true;
      }
    } else if (v == "screenshot") {
      if (!(words >> c.text)) return fail("screenshot needs a path");
    } else if (v != "undo" && v != "redo" && v != "reset" && v != "commit" && v != "play" &&
               v != "pause" && v != "step") {
      return fail("unknown command '" + v + "'");
    }
    std::string extra;
    if (words >> extra) return fail("unexpected '" + extra + "'");
    out.push_back(c);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const ScriptCommand& a, const ScriptCommand& b) { return a.frame < b.frame; });
  commands = std::move(out);
  return {};
}

std::string read_script(const std::string& path, std::vector<ScriptCommand>& commands) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return path + ": cannot open the gesture script";
  std::ostringstream text;
  text << in.rdbuf();
  return parse_script(text.str(), path, commands);
}

}  // namespace posable::simulator
