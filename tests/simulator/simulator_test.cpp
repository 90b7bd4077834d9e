// End to end: the simulator, run headless over the bundled model and session, follows a gesture
// script. The dragged handle ends under the script's last touch and the frames change where the
// model moved and nowhere far from it.
#include <unistd.h>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <stb_image.h>
#include <nlohmann/json.hpp>

#include <glm/glm.hpp>

#include <simulator/config.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const glm::ivec2 size{640, 360};

fs::path temp_dir(const std::string& name) {
  // One folder per test process: the same tests may run in other checkouts at once.
  fs::path dir =
      fs::temp_directory_path() / ("posable_simulator_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int run(const fs::path& dir, const std::string& script, int frames, const std::string& extra = "") {
  std::ofstream(dir / "script.txt") << script;
  const std::string command = std::string(POSABLE_SIMULATOR) + " --headless --size " +
                              std::to_string(size.x) + "x" + std::to_string(size.y) + " --frames " +
                              std::to_string(frames) + " --script " +
                              (dir / "script.txt").string() + " --out " + (dir / "out").string() +
                              " " + extra + " > " + (dir / "log.txt").string() + " 2>&1";
  return std::system(command.c_str());
}

json frames_of(const fs::path& dir) {
  std::ifstream in(dir / "out" / "frames.json");
  return json::parse(in, nullptr, false);
}

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
};

Image read_png(const fs::path& path) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(path.string().c_str(), &image.width, &image.height, &channels, 4);
  if (data != nullptr) {
    image.rgba.assign(data, data + static_cast<std::ptrdiff_t>(4) * image.width * image.height);
    stbi_image_free(data);
  }
  return image;
}

std::string log_of(const fs::path& dir) {
  std::ifstream in(dir / "log.txt");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The script's start: a tracked frame of the bundled session, held still.
const std::string hold = "0 seek 1.0\n0 pause\n";

}  // namespace

TEST(Simulator, DragsAHandleWhereTheScriptSays) {
  ASSERT_FALSE(posable::simulator::default_session().empty()) << "no bundled session";
  const fs::path dir = temp_dir("drag");
  ASSERT_EQ(run(dir, hold, 1), 0) << log_of(dir);
  const json first = frames_of(dir);
  ASSERT_TRUE(first.is_array() && first.size() == 1u) << log_of(dir);
  ASSERT_TRUE(first[0]["rigged"].get<bool>());
  ASSERT_EQ(first[0]["tracking"], "normal");

  // The handle furthest on screen from every other one, well inside the view.
  const json& handles = first[0]["handles"];
  int chosen = -1;
  float best = 0.0f;
  for (std::size_t j = 0; j < handles.size(); ++j) {
    const glm::vec2 p(handles[j][0].get<float>(), handles[j][1].get<float>());
    if (p.x < 80 || p.y < 80 || p.x > size.x - 80 || p.y > size.y - 80) continue;
    float gap = 1e9f;
    for (std::size_t k = 0; k < handles.size(); ++k) {
      const glm::vec2 q(handles[k][0].get<float>(), handles[k][1].get<float>());
      if (k != j) gap = std::min(gap, glm::length(p - q));
    }
    if (gap > best) {
      best = gap;
      chosen = static_cast<int>(j);
    }
  }
  ASSERT_GE(chosen, 0);
  const glm::vec2 start(handles[chosen][0].get<float>(), handles[chosen][1].get<float>());
  const glm::vec2 delta = glm::vec2(size.x / 2, size.y / 2) - start;
  const glm::vec2 step =
      glm::length(delta) > 1.0f ? 50.0f * glm::normalize(delta) : glm::vec2(50.0f, 0.0f);
  const glm::vec2 end = start + step;

  std::ostringstream script;
  script << hold << "2 down 1 " << start.x << " " << start.y << "\n";
  for (int i = 1; i <= 4; ++i) {
    const glm::vec2 p = start + step * (static_cast<float>(i) / 4.0f);
    script << (2 + i) << " move 1 " << p.x << " " << p.y << "\n";
  }
  script << "7 up 1 " << end.x << " " << end.y << "\n";
  ASSERT_EQ(run(dir, script.str(), 9), 0) << log_of(dir);
  const json frames = frames_of(dir);
  ASSERT_EQ(frames.size(), 9u);
  const json& last = frames[8];
  EXPECT_EQ(last["selected"].get<int>(), chosen);
  EXPECT_NEAR(last["selected_pixel"][0].get<float>(), end.x, 2.0f);
  EXPECT_NEAR(last["selected_pixel"][1].get<float>(), end.y, 2.0f);
  EXPECT_EQ(last["source_frame"], frames[0]["source_frame"]) << "the replay was held still";

  // The frames differ around the drag and nowhere far from the model.
  const Image before = read_png(dir / "out" / "frame_0001.png");
  const Image after = read_png(dir / "out" / "frame_0008.png");
  ASSERT_EQ(before.width, size.x);
  ASSERT_EQ(after.width, size.x);
  auto differs = [&](int x, int y) {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * size.x + x);
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(before.rgba[i + c] - after.rgba[i + c]));
    return d > 24;
  };
  // The selected handle is drawn blue, and nothing else in the scene is: it shows at the end point
  // after the drag, and was nowhere near there before.
  auto blue = [&](const Image& image, int x, int y) {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * size.x + x);
    return image.rgba[i + 2] > image.rgba[i] + 60;
  };
  int blue_after = 0;
  int blue_before = 0;
  for (int y = int(end.y) - 12; y <= int(end.y) + 12; ++y) {
    for (int x = int(end.x) - 12; x <= int(end.x) + 12; ++x) {
      blue_after += blue(after, x, y) ? 1 : 0;
      blue_before += blue(before, x, y) ? 1 : 0;
    }
  }
  EXPECT_GE(blue_after, 5) << "the handle arrived at the end point";
  EXPECT_EQ(blue_before, 0);
  int far = 0;
  for (int y = 0; y < size.y; ++y) {
    for (int x = 0; x < size.x; ++x) {
      float nearest = 1e9f;
      for (std::size_t k = 0; k < handles.size(); ++k) {
        const glm::vec2 q(handles[k][0].get<float>(), handles[k][1].get<float>());
        nearest = std::min(nearest, glm::length(glm::vec2(x, y) - q));
      }
      if (nearest > 160.0f && differs(x, y)) ++far;
    }
  }
  EXPECT_EQ(far, 0) << "pixels far from the model changed";

  // The autosaved session holds the new pose.
  std::ifstream saved(dir / "out" / "session.json");
  const json session = json::parse(saved, nullptr, false);
  ASSERT_TRUE(session.is_object());
  EXPECT_EQ(session["handles"], 24);
  EXPECT_EQ(session["pose"].size(), handles.size());
}

TEST(Simulator, UndoInTheScriptPutsThePoseBack) {
  const fs::path dir = temp_dir("undo");
  ASSERT_EQ(run(dir, hold, 1), 0) << log_of(dir);
  const json first = frames_of(dir);
  const json& h = first[0]["handles"];
  ASSERT_FALSE(h.empty());
  auto saved_pose = [&] {
    std::ifstream in(dir / "out" / "session.json");
    return json::parse(in, nullptr, false)["pose"];
  };
  const json rest = saved_pose();
  const float x = h[0][0].get<float>(), y = h[0][1].get<float>();
  std::ostringstream script;
  script << hold << "1 down 1 " << x << " " << y << "\n2 move 1 " << x + 30 << " " << y
         << "\n3 up 1 " << x + 30 << " " << y << "\n";
  ASSERT_EQ(run(dir, script.str(), 5), 0) << log_of(dir);
  EXPECT_NE(saved_pose(), rest);
  script << "4 undo\n";
  ASSERT_EQ(run(dir, script.str(), 6), 0) << log_of(dir);
  EXPECT_EQ(saved_pose(), rest) << "undo gives back the pose bit for bit";
}

TEST(Simulator, BadArgumentsAndFilesFailWithAMessage) {
  const fs::path dir = temp_dir("bad");
  EXPECT_NE(run(dir, "0 frobnicate\n", 1), 0);
  EXPECT_NE(log_of(dir).find("unknown command"), std::string::npos) << log_of(dir);
  EXPECT_NE(run(dir, "", 1, (dir / "missing.glb").string()), 0);
  EXPECT_NE(log_of(dir).find("missing.glb"), std::string::npos) << log_of(dir);
  EXPECT_NE(run(dir, "", 1, "--session " + (dir / "nowhere").string()), 0);
  EXPECT_NE(log_of(dir).find("nowhere"), std::string::npos) << log_of(dir);
}

TEST(Simulator, ParsesItsCommandLine) {
  posable::simulator::Config config;
  const char* args[] = {"posable",    "model.obj", "--handles", "12",    "--size", "800x600",
                        "--headless", "--frames",  "3",         "--out", "/tmp/x"};
  ASSERT_EQ(posable::simulator::parse_command_line(11, args, config), "");
  EXPECT_EQ(config.model, "model.obj");
  EXPECT_EQ(config.handles, 12);
  EXPECT_EQ(config.size, glm::ivec2(800, 600));
  EXPECT_EQ(config.frames, 3);
  const char* bad[] = {"posable", "--handles", "many"};
  EXPECT_NE(posable::simulator::parse_command_line(3, bad, config), "");
  const char* marker[] = {"posable", "--marker", "0"};
  EXPECT_NE(posable::simulator::parse_command_line(3, marker, config).find("--calibration"),
            std::string::npos);
}

// The bundled model stands on the bundled board whole in the view in every tracked frame of the
// bundled session, as the camera walks around and comes closer.
TEST(Simulator, TheBundledModelStaysWholeInTheViewThroughTheSession) {
  const fs::path dir = temp_dir("whole");
  ASSERT_EQ(run(dir, "", 149, "--no-frames"), 0) << log_of(dir);
  const json frames = frames_of(dir);
  ASSERT_EQ(frames.size(), 149u);
  int shown = 0;
  for (const json& f : frames) {
    if (!f["model_shown"].get<bool>()) continue;
    ++shown;
    const json& r = f["model_rect"];
    EXPECT_GE(r[0].get<float>(), 0.0f) << "frame " << f["frame"];
    EXPECT_GE(r[1].get<float>(), 0.0f) << "frame " << f["frame"];
    EXPECT_LE(r[2].get<float>(), float(size.x)) << "frame " << f["frame"];
    EXPECT_LE(r[3].get<float>(), float(size.y)) << "frame " << f["frame"];
  }
  EXPECT_GE(shown, 140);
}
