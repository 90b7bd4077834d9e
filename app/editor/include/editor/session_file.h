#pragma once
// The saved editing session: a small JSON document with everything needed to come back to where
// the person was (which model, where it stands, at how many handles, in which pose, and where the
// camera or replay was). Written atomically, so a crash mid-write leaves the previous file.
// Thread-safe: pure functions and plain data.
//
// Format (version 1):
//   { "format": "posable-session", "version": 1,
//     "model": "/path/model.glb",          the file the session was made from
//     "committed_model": "committed.glb",  optional: the baked model after Commit, relative to the
//                                          session file's folder
//     "handles": 24, "mode": "translate" | "rotate",
//     "placement": { "position": [x, y, z], "yaw": r, "scale": s },   optional: absent until the
//                                          model has first been stood on the ground
//     "pose": [ { "rotation": [w, x, y, z], "translation": [x, y, z] }, ... ],
//     "view": { "replay_session": "DIR", "replay_seconds": t, "free_camera": false,
//               "camera_to_world": [16 numbers, column-major] } }

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include <editor/placement.h>
#include <scene/pose.h>

namespace posable::editor {

/// Where the camera was: the replayed session and its position, or a free camera pose.
struct ViewState {
  std::string replay_session;  // folder; empty for none
  double replay_seconds = 0.0;
  bool free_camera = false;
  glm::mat4 camera_to_world{1.0f};
  bool operator==(const ViewState&) const = default;
};

struct SessionState {
  std::string model_path;
  std::string committed_model;  // relative to the session file's folder; empty when none
  int handles = 0;
  bool rotate_mode = false;
  std::optional<Placement> placement;  // empty: not yet stood on the ground
  scene::Pose pose;                    // empty: the rest pose
  ViewState view;
  bool operator==(const SessionState&) const = default;
};

/// The JSON text of a state (numbers written so that floats read back bit for bit).
std::string session_to_json(const SessionState& state);

/// Parses session JSON; on failure returns false and sets `error` to the problem (the caller adds
/// the file name). `state` is only written on success.
bool session_from_json(const std::string& text, SessionState& state, std::string& error);

/// Writes `state` to `path` atomically (temporary file beside it, then rename), creating the
/// folder if needed. Returns "" or a message naming the file and the problem.
std::string save_session_file(const SessionState& state, const std::string& path);

/// Reads a session file. Returns "" or a message naming the file and the problem; `state` is
/// only written on success.
std::string load_session_file(const std::string& path, SessionState& state);

/// Writes bytes to `path` atomically, creating its folder. Returns "" or a message.
std::string write_file_atomic(const std::string& path, const std::string& bytes);

}  // namespace posable::editor
