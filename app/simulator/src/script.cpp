#include <simulator/script.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <glm/glm.hpp>

namespace posable::simulator {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

bool read_switch(std::istream& words, bool& on) {
  std::string word;
  if (!(words >> word) || (word != "on" && word != "off")) return false;
  on = word == "on";
  return true;
}

// Reads the command's arguments after its name; returns "" or what is wrong.
std::string read_arguments(std::istream& words, app::Command& command) {
  using namespace app::command;
  return std::visit(
      Overloaded{
          [&](SetMode& c) -> std::string {
            std::string mode;
            if (!(words >> mode) || (mode != "translate" && mode != "rotate")) {
              return "mode needs translate or rotate";
            }
            c.mode = mode == "rotate" ? posing::DragMode::Rotate : posing::DragMode::Translate;
            return {};
          },
          [&](SetHandleCount& c) -> std::string {
            if (!(words >> c.count) || c.count < 1) return "handles needs a positive count";
            return {};
          },
          [&](Seek& c) -> std::string {
            if (!(words >> c.seconds) || c.seconds < 0) return "seek needs seconds (0 or more)";
            return {};
          },
          [&](PlaceAt& c) -> std::string {
            if (!(words >> c.view_pixel.x >> c.view_pixel.y)) return "place needs a position: X Y";
            return {};
          },
          [&](SetPlacementTool& c) -> std::string {
            return read_switch(words, c.on) ? "" : "placing needs on or off";
          },
          [&](SetSize& c) -> std::string {
            if (!(words >> c.metres) || !(c.metres > 0.0f)) return "size needs metres (above 0)";
            return {};
          },
          [&](SetTurn& c) -> std::string {
            float degrees = 0.0f;
            if (!(words >> degrees)) return "turn needs degrees";
            c.radians = glm::radians(degrees);
            return {};
          },
          [&](OpenModel& c) -> std::string { return words >> c.path ? "" : "open needs a path"; },
          [&](Export& c) -> std::string {
            if (!(words >> c.path)) return "export needs a path";
            std::string kind;
            if (words >> kind) {
              if (kind != "baked") return "export takes an optional 'baked', not '" + kind + "'";
              c.baked = true;
            }
            return {};
          },
          [&](Screenshot& c) -> std::string {
            if (!(words >> c.path)) return "screenshot needs a path";
            std::string what;
            if (words >> what) {
              if (what != "noui") return "screenshot takes an optional 'noui', not '" + what + "'";
              c.with_ui = false;
            }
            return {};
          },
          [&](SetShading& c) -> std::string {
            std::string view;
            words >> view;
            if (view == "colours") {
              c.mode = render::ShadeMode::Lit;
            } else if (view == "bones") {
              c.mode = render::ShadeMode::Segmentation;
            } else if (view == "heat") {
              c.mode = render::ShadeMode::BoneHeat;
            } else {
              return "view needs colours, bones or heat";
            }
            return {};
          },
          [&](ShowHandles& c) -> std::string {
            return read_switch(words, c.on) ? "" : "show-handles needs on or off";
          },
          [](auto&) -> std::string { return {}; },  // commands without arguments
      },
      command);
}

}  // namespace

std::string parse_script(const std::string& text, const std::string& name,
                         std::vector<ScriptLine>& lines) {
  std::vector<ScriptLine> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    ScriptLine parsed;
    parsed.line = number;
    auto fail = [&](const std::string& why) {
      std::string message = name;
      message.append(":").append(std::to_string(number)).append(": ").append(why);
      return message;
    };
    if (!(words >> parsed.frame)) {
      std::string rest;
      if (std::istringstream(line) >> rest) return fail("expected a frame number first");
      continue;  // blank
    }
    if (parsed.frame < 0) return fail("frame numbers start at 0");
    std::string verb;
    if (!(words >> verb)) return fail("expected a command after the frame number");
    if (verb == "down" || verb == "move" || verb == "up" || verb == "cancel") {
      posing::TouchEvent touch;
      if (!(words >> touch.id >> touch.position.x >> touch.position.y)) {
        return fail(verb + " needs a touch id and a position: ID X Y");
      }
      touch.phase = verb == "down"   ? posing::TouchPhase::Began
                    : verb == "move" ? posing::TouchPhase::Moved
                    : verb == "up"   ? posing::TouchPhase::Ended
                                     : posing::TouchPhase::Cancelled;
      touch.time = parsed.frame / 30.0;
      parsed.touch = touch;
    } else {
      if (!app::command_named(verb, parsed.command)) return fail("unknown command '" + verb + "'");
      if (std::string problem = read_arguments(words, parsed.command); !problem.empty()) {
        return fail(problem);
      }
    }
    std::string extra;
    if (words >> extra) return fail("unexpected '" + extra + "'");
    out.push_back(std::move(parsed));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const ScriptLine& a, const ScriptLine& b) { return a.frame < b.frame; });
  lines = std::move(out);
  return {};
}

std::string read_script(const std::string& path, std::vector<ScriptLine>& lines) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return path + ": cannot open the gesture script";
  std::ostringstream text;
  text << in.rdbuf();
  return parse_script(text.str(), path, lines);
}

}  // namespace posable::simulator
