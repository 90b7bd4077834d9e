#pragma once
// Everything a person can ask of the app besides touching the view, as typed values: the panel,
// the simulator's gesture scripts and any phone UI send these to App::command(). This is the one
// list; each command's `name` is the word scripts use for it.
//
// Thread-safe: plain data and pure functions.

#include <posing/pose_editor.h>
#include <render/renderer.h>

#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <variant>

namespace posable::app {

namespace command {

struct SetMode {  // what a one-finger drag on a handle does
  static constexpr const char* name = "mode";
  posing::DragMode mode = posing::DragMode::Translate;
};
struct SetHandleCount {  // re-rig at this many handles, keeping the pose
  static constexpr const char* name = "handles";
  int count = 24;
};
struct CancelRig {
  static constexpr const char* name = "cancel-rig";
};
struct Undo {
  static constexpr const char* name = "undo";
};
struct Redo {
  static constexpr const char* name = "redo";
};
struct ResetPose {
  static constexpr const char* name = "reset";
};
struct Commit {  // bake the pose into the rest shape and re-rig it
  static constexpr const char* name = "commit";
};
struct Play {
  static constexpr const char* name = "play";
};
struct Pause {
  static constexpr const char* name = "pause";
};
struct Step {  // one camera frame further, paused
  static constexpr const char* name = "step";
};
struct Seek {
  static constexpr const char* name = "seek";
  double seconds = 0.0;
};
struct PlaceAt {  // stand the model on the plane under this view pixel
  static constexpr const char* name = "place";
  glm::vec2 view_pixel{0.0f};
};
struct SetPlacementTool {  // one finger places the model, two scale and turn it
  static constexpr const char* name = "placing";
  bool on = false;
};
struct SetSize {  // the model's largest side, metres
  static constexpr const char* name = "size";
  float metres = 0.25f;
};
struct SetTurn {  // the model's turn about the world's up, radians counter-clockwise from above
  static constexpr const char* name = "turn";
  float radians = 0.0f;
};
struct OpenModel {
  static constexpr const char* name = "open";
  std::string path;
};
struct Export {  // empty path: a new file in the export folder
  static constexpr const char* name = "export";
  std::string path;
  bool baked = false;
};
struct Screenshot {  // empty path: a new file in the export folder
  static constexpr const char* name = "screenshot";
  std::string path;
  bool with_ui = true;
};
struct SetShading {
  static constexpr const char* name = "view";
  render::ShadeMode mode = render::ShadeMode::Lit;
};
struct ShowHandles {
  static constexpr const char* name = "show-handles";
  bool on = true;
};

}  // namespace command

using Command =
    std::variant<command::SetMode, command::SetHandleCount, command::CancelRig, command::Undo,
                 command::Redo, command::ResetPose, command::Commit, command::Play, command::Pause,
                 command::Step, command::Seek, command::PlaceAt, command::SetPlacementTool,
                 command::SetSize, command::SetTurn, command::OpenModel, command::Export,
                 command::Screenshot, command::SetShading, command::ShowHandles>;

/// The script word of a command.
const char* name_of(const Command& command);

/// A command with default payload from its script word; false when no command has that name.
bool command_named(std::string_view name, Command& command);

}  // namespace posable::app
