// The session file: a bit-exact round trip, atomic writes, and clear errors for bad files.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <editor/session_file.h>

namespace fs = std::filesystem;
using namespace posable;

namespace {

editor::SessionState sample_state() {
  editor::SessionState s;
  s.model_path = "/models/trex.glb";
  s.handles = 17;
  s.rotate_mode = true;
  s.placement = posable::editor::Placement{};
  s.placement->position = {0.1f, -0.0234567f, 1.0f / 3.0f};
  s.placement->yaw = 0.7f;
  s.placement->scale = 0.0123f;
  for (int i = 0; i < 5; ++i) {
    scene::JointTransform t;
    t.rotation = glm::normalize(glm::quat(1.0f, 0.1f * i, -0.37f, 1.0f / 7.0f));
    t.translation = {0.1f * i, 1.0f / (i + 3.0f), -2.5e-7f};
    s.pose.local.push_back(t);
  }
  s.view.replay_session = "assets/sessions/x";
  s.view.replay_seconds = 3.25;
  s.view.free_camera = true;
  s.view.camera_to_world[3] = glm::vec4(0.3f, 1.1f, -0.9f, 1.0f);
  return s;
}

fs::path temp_dir(const std::string& name) {
  // One folder per test process: the same tests may run in other checkouts at once.
  fs::path dir =
      fs::temp_directory_path() / ("posable_editor_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(SessionFile, RoundTripsBitForBit) {
  const editor::SessionState s = sample_state();
  editor::SessionState back;
  std::string error;
  ASSERT_TRUE(editor::session_from_json(editor::session_to_json(s), back, error)) << error;
  EXPECT_EQ(back, s);
}

TEST(SessionFile, APlacementIsWrittenOnlyOnceTheModelStands) {
  editor::SessionState s = sample_state();
  s.placement.reset();
  const std::string text = editor::session_to_json(s);
  EXPECT_EQ(text.find("\"placement\""), std::string::npos);
  editor::SessionState back;
  std::string error;
  ASSERT_TRUE(editor::session_from_json(text, back, error)) << error;
  EXPECT_EQ(back, s);
  // A placement that is there must be whole.
  ASSERT_FALSE(editor::session_from_json(
      R"({"format":"posable-session","version":1,"model":"m.glb","handles":3,"placement":{"yaw":1}})",
      back, error));
  EXPECT_NE(error.find("placement"), std::string::npos) << error;
}

TEST(SessionFile, SavesAtomicallyAndLoads) {
  const fs::path dir = temp_dir("file");
  const std::string path = (dir / "nested" / "session.json").string();
  ASSERT_EQ(editor::save_session_file(sample_state(), path), "");
  for (const auto& entry : fs::directory_iterator(dir / "nested")) {
    EXPECT_EQ(entry.path().filename(), "session.json") << "temporary file left behind";
  }
  editor::SessionState back;
  ASSERT_EQ(editor::load_session_file(path, back), "");
  EXPECT_EQ(back, sample_state());
}

TEST(SessionFile, BadFilesGiveErrorsAndLeaveTheStateAlone) {
  const fs::path dir = temp_dir("bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"empty.json", ""},
      {"garbage.json", "\x01\x02not json"},
      {"array.json", "[1, 2]"},
      {"other.json", R"({"format": "something-else", "version": 1})"},
      {"version.json", R"({"format": "posable-session", "version": 9})"},
      // 2^32 + 1, which an int cast would read as 1.
      {"wrapped_version.json",
       R"({"format":"posable-session","version":4294967297,"model":"m.glb","handles":4,
           "placement":{"position":[0,0,0],"yaw":0,"scale":1}})"},
      {"nomodel.json", R"({"format": "posable-session", "version": 1, "handles": 3})"},
      {"handles.json",
       R"({"format":"posable-session","version":1,"model":"m.glb","handles":-4,
           "placement":{"position":[0,0,0],"yaw":0,"scale":1}})"},
      {"scale.json",
       R"({"format":"posable-session","version":1,"model":"m.glb","handles":4,
           "placement":{"position":[0,0,0],"yaw":0,"scale":0}})"},
      {"pose.json",
       R"({"format":"posable-session","version":1,"model":"m.glb","handles":4,
           "placement":{"position":[0,0,0],"yaw":0,"scale":1},
           "pose":[{"rotation":[2,0,0,0],"translation":[0,0,0]}]})"},
      {"escape.json",
       R"({"format":"posable-session","version":1,"model":"m.glb","handles":4,
           "committed_model":"../../etc/x.glb",
           "placement":{"position":[0,0,0],"yaw":0,"scale":1}})"},
      {"mode.json",
       R"({"format":"posable-session","version":1,"model":"m.glb","handles":4,"mode":{}})"},
      {"format.json", R"({"format": 7, "version": 1})"},
      {"free_camera.json",
       R"({"format":"posable-session","version":1,"model":"m.glb","handles":4,
           "view":{"free_camera":"yes"}})"},
  };
  for (const auto& [name, text] : cases) {
    const fs::path path = dir / name;
    std::ofstream(path, std::ios::binary) << text;
    editor::SessionState state = sample_state();
    const std::string error = editor::load_session_file(path.string(), state);
    EXPECT_NE(error, "") << name;
    EXPECT_NE(error.find(name), std::string::npos) << "the message names the file: " << error;
    EXPECT_EQ(state, sample_state()) << name;
  }
  editor::SessionState state = sample_state();
  EXPECT_NE(editor::load_session_file((dir / "missing.json").string(), state), "");
  EXPECT_EQ(state, sample_state());
}
