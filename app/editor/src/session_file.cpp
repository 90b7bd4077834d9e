#include <editor/session_file.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <base/atomic_file.h>
#include <nlohmann/json.hpp>

namespace posable::editor {
namespace {

using nlohmann::json;

constexpr const char* format_name = "posable-session";
constexpr int format_version = 1;

json vec(const float* v, int n) {
  json a = json::array();
  for (int i = 0; i < n; ++i) a.push_back(v[i]);
  return a;
}

// Reads `n` finite numbers from `node`; false when it is not such an array.
bool read_floats(const json& node, float* out, int n) {
  if (!node.is_array() || node.size() != static_cast<std::size_t>(n)) return false;
  for (int i = 0; i < n; ++i) {
    const json& x = node[static_cast<std::size_t>(i)];
    if (!x.is_number()) return false;
    out[i] = x.get<float>();
    if (!std::isfinite(out[i])) return false;
  }
  return true;
}

}  // namespace

std::string session_to_json(const SessionState& state) {
  json j;
  j["format"] = format_name;
  j["version"] = format_version;
  j["model"] = state.model_path;
  if (!state.committed_model.empty()) j["committed_model"] = state.committed_model;
  j["handles"] = state.handles;
  j["mode"] = state.rotate_mode ? "rotate" : "translate";
  if (state.placement) {
    j["placement"] = {{"position", vec(&state.placement->position.x, 3)},
                      {"yaw", state.placement->yaw},
                      {"scale", state.placement->scale}};
  }
  json pose = json::array();
  for (const scene::JointTransform& t : state.pose.local) {
    const float r[4] = {t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z};
    pose.push_back({{"rotation", vec(r, 4)}, {"translation", vec(&t.translation.x, 3)}});
  }
  j["pose"] = pose;
  j["view"] = {{"replay_session", state.view.replay_session},
               {"replay_seconds", state.view.replay_seconds},
               {"free_camera", state.view.free_camera},
               {"camera_to_world", vec(&state.view.camera_to_world[0][0], 16)}};
  return j.dump(2) + "\n";
}

namespace {

bool read_session(const std::string& text, SessionState& state, std::string& error) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = "is not a JSON object";
    return false;
  }
  if (j.value("format", std::string()) != format_name) {
    error = "is not a Posable session (\"format\" is not \"posable-session\")";
    return false;
  }
  if (!j.contains("version") || !j["version"].is_number_integer() ||
      j["version"].get<long long>() != format_version) {
    error = "has an unsupported \"version\" (this build reads version 1)";
    return false;
  }
  SessionState s;
  if (!j.contains("model") || !j["model"].is_string() || j["model"].get<std::string>().empty()) {
    error = "names no \"model\"";
    return false;
  }
  s.model_path = j["model"].get<std::string>();
  if (j.contains("committed_model")) {
    if (!j["committed_model"].is_string()) {
      error = "has a \"committed_model\" that is not a string";
      return false;
    }
    s.committed_model = j["committed_model"].get<std::string>();
    const std::filesystem::path rel(s.committed_model);
    if (rel.is_absolute() || rel.has_parent_path()) {
      error = "has a \"committed_model\" outside the session's folder";
      return false;
    }
  }
  if (!j.contains("handles") || !j["handles"].is_number_integer() ||
      j["handles"].get<long long>() < 1 || j["handles"].get<long long>() > 100000) {
    error = "has no valid \"handles\" (a whole number from 1 to 100000)";
    return false;
  }
  s.handles = j["handles"].get<int>();
  const std::string mode = j.value("mode", std::string("translate"));
  if (mode != "translate" && mode != "rotate") {
    error = "has an unknown \"mode\" \"" + mode + "\"";
    return false;
  }
  s.rotate_mode = mode == "rotate";

  if (j.contains("placement")) {
    const json& placement = j["placement"];
    Placement p;
    if (!placement.is_object() ||
        !read_floats(placement.value("position", json()), &p.position.x, 3) ||
        !placement.contains("yaw") || !read_floats(json::array({placement["yaw"]}), &p.yaw, 1) ||
        !placement.contains("scale") ||
        !read_floats(json::array({placement["scale"]}), &p.scale, 1) || !(p.scale > 0.0f)) {
      error = "has no valid \"placement\" (position [x, y, z], yaw, a positive scale)";
      return false;
    }
    s.placement = p;
  }

  const json& pose = j.value("pose", json::array());
  if (!pose.is_array()) {
    error = "has a \"pose\" that is not an array";
    return false;
  }
  for (std::size_t i = 0; i < pose.size(); ++i) {
    const json& t = pose[i];
    scene::JointTransform jt;
    float r[4];
    if (!t.is_object() || !read_floats(t.value("rotation", json()), r, 4) ||
        !read_floats(t.value("translation", json()), &jt.translation.x, 3)) {
      error = "has a bad \"pose\" entry " + std::to_string(i) +
              " (needs rotation [w, x, y, z] and translation [x, y, z])";
      return false;
    }
    jt.rotation = glm::quat(r[0], r[1], r[2], r[3]);
    const float norm = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
    if (std::abs(norm - 1.0f) > 1e-3f) {
      error =
          "has a \"pose\" entry " + std::to_string(i) + " whose rotation is not a unit quaternion";
      return false;
    }
    s.pose.local.push_back(jt);
  }

  if (j.contains("view")) {
    const json& view = j["view"];
    if (!view.is_object()) {
      error = "has a \"view\" that is not an object";
      return false;
    }
    s.view.replay_session = view.value("replay_session", std::string());
    const json seconds = view.value("replay_seconds", json(0.0));
    if (!seconds.is_number() || !std::isfinite(seconds.get<double>())) {
      error = "has a bad \"view.replay_seconds\"";
      return false;
    }
    s.view.replay_seconds = seconds.get<double>();
    s.view.free_camera = view.value("free_camera", false);
    if (view.contains("camera_to_world") &&
        !read_floats(view["camera_to_world"], &s.view.camera_to_world[0][0], 16)) {
      error = "has a bad \"view.camera_to_world\" (16 numbers)";
      return false;
    }
  }
  state = std::move(s);
  return true;
}

}  // namespace

bool session_from_json(const std::string& text, SessionState& state, std::string& error) {
  // A field of another type than its default (a "mode" that is an object) makes the JSON
  // library's value() throw; such a file is refused like any other bad one.
  try {
    return read_session(text, state, error);
  } catch (const json::exception& e) {
    error = std::string("has a field of the wrong type (") + e.what() + ")";
    return false;
  }
}

std::string write_file_atomic(const std::string& path, const std::string& bytes) {
  return posable::write_file_atomic(path, bytes, {.create_folder = true}).message();
}

std::string save_session_file(const SessionState& state, const std::string& path) {
  return write_file_atomic(path, session_to_json(state));
}

std::string load_session_file(const std::string& path, SessionState& state) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return path + ": no such session file";
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > (64u << 20)) return path + ": cannot read, or larger than 64 MiB";
  std::ifstream in(path, std::ios::binary);
  if (!in) return path + ": cannot open";
  std::ostringstream text;
  text << in.rdbuf();
  std::string error;
  if (!session_from_json(text.str(), state, error)) return path + ": " + error;
  return {};
}

}  // namespace posable::editor
