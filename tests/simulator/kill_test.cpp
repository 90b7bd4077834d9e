// Nothing is lost when the app dies mid-write: the simulator runs a gesture script that poses the
// bundled model handle by handle, autosaving after every gesture and exporting twice, and is
// killed (SIGKILL, no chance to clean up) at random moments, many times, in the same folder. After
// every kill the autosaved state is one of the states a complete run passes through, whole, bit
// for bit; every export that exists is the complete one; and --resume brings back the pose of
// the last completed gesture, to the pixel.
//
// POSABLE_KILL_ROUNDS sets the number of kills (default 10).

#include <gtest/gtest.h>
#include <scene/import.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* const size_arg = "640x360";
const glm::vec2 view(640.0f, 360.0f);

fs::path fresh(const std::string& name) {
  fs::path dir =
      fs::temp_directory_path() / ("posable_kill_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Starts the simulator headless on `script` into `out`; returns its process id.
pid_t start(const fs::path& out, const fs::path& script, int frames, bool resume) {
  std::vector<std::string> args = {
      POSABLE_SIMULATOR,      "--headless", "--no-frames",   "--size", size_arg,    "--frames",
      std::to_string(frames), "--script",   script.string(), "--out",  out.string()};
  if (resume) args.emplace_back("--resume");
  const std::string log = (out.parent_path() / (out.filename().string() + ".log")).string();
  std::cout.flush();  // or the child would write out what this process has buffered
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (std::FILE* f = std::freopen(log.c_str(), "a", stdout)) (void)f;
    ::dup2(::fileno(stdout), 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int finish(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int run(const fs::path& out, const fs::path& script, int frames, bool resume = false) {
  return finish(start(out, script, frames, resume));
}

json handles_of_last_frame(const fs::path& out) {
  const json frames = json::parse(read(out / "frames.json"), nullptr, false);
  if (!frames.is_array() || frames.empty()) return {};
  return frames.back()["handles"];
}

const std::string hold = "0 seek 1.0\n0 pause\n";

// A saved state without where the camera was: the first save of a run comes before the first
// camera frame, the later ones after, and both hold the same editing state.
std::string editing_state(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  if (!j.is_object()) return {};
  j.erase("view");
  return j.dump();
}

// The script of the first `gestures` drags, each of a handle by 30 pixels, with exports after the
// second and the fourth. Frames: 2 per gesture apart from the first frame, then 3 to settle.
struct Plan {
  std::vector<glm::vec2> handles;  // where each dragged handle starts, in view pixels
  fs::path exports;
  [[nodiscard]] std::string script(int gestures) const {
    std::ostringstream s;
    s << hold;
    for (int g = 0; g < gestures; ++g) {
      const glm::vec2 p = handles[static_cast<std::size_t>(g)];
      const int f = 1 + 6 * g;
      s << f << " down 1 " << p.x << " " << p.y << "\n";
      for (int i = 1; i <= 3; ++i) s << f + i << " move 1 " << p.x + 10 * i << " " << p.y << "\n";
      s << f + 4 << " up 1 " << p.x + 30 << " " << p.y << "\n";
      if (g == 1 || g == 3) {
        s << f + 5 << " export " << (exports / ("after_" + std::to_string(g + 1) + ".glb")).string()
          << "\n";
      }
    }
    return s.str();
  }
  [[nodiscard]] int frames(int gestures) const { return 1 + 6 * gestures + 3; }
};

TEST(Kill, SavesAreWholeAndResumeRestoresTheLastGesture) {
  const fs::path root = fresh("root");
  constexpr int gestures = 4;
  Plan plan;
  plan.exports = root / "exports";
  fs::create_directories(plan.exports);

  // Every state a complete run passes through (after 0, 1, ... gestures), with the handles it
  // shows, and the complete exports. Each gesture drags the handle (not dragged before) farthest
  // from the others where the previous gestures left them.
  std::vector<std::string> states;
  std::vector<json> shown;
  std::vector<int> dragged;
  double full_seconds = 0.0;
  double start_seconds = 0.0;  // of the run without gestures: loading, rigging, the first save
  for (int g = 0; g <= gestures; ++g) {
    const fs::path out = root / ("reference_" + std::to_string(g));
    const fs::path script = root / ("script_" + std::to_string(g) + ".txt");
    std::ofstream(script) << plan.script(g);
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(run(out, script, plan.frames(g)), 0) << read(out.string() + ".log");
    full_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (g == 0) start_seconds = full_seconds;
    states.push_back(editing_state(read(out / "session.json")));
    ASSERT_FALSE(states.back().empty());
    shown.push_back(handles_of_last_frame(out));
    const json& h = shown.back();
    ASSERT_TRUE(h.is_array() && h.size() > static_cast<std::size_t>(gestures))
        << read(out.string() + ".log");
    if (g > 0) {
      EXPECT_TRUE(states[states.size() - 1] != states[states.size() - 2]) << "gesture " << g;
    }
    if (g == gestures) break;
    int chosen = -1;
    float best = 0.0f;
    for (std::size_t j = 0; j < h.size(); ++j) {
      const glm::vec2 p(h[j][0].get<float>(), h[j][1].get<float>());
      if (p.x < 40 || p.y < 40 || p.x > view.x - 80 || p.y > view.y - 40) continue;
      if (std::find(dragged.begin(), dragged.end(), static_cast<int>(j)) != dragged.end()) continue;
      float gap = 1e9f;
      for (std::size_t k = 0; k < h.size(); ++k) {
        const glm::vec2 q(h[k][0].get<float>(), h[k][1].get<float>());
        if (k != j) gap = std::min(gap, glm::length(p - q));
      }
      if (gap > best) {
        best = gap;
        chosen = static_cast<int>(j);
      }
    }
    ASSERT_GE(chosen, 0);
    dragged.push_back(chosen);
    plan.handles.emplace_back(h[chosen][0].get<float>(), h[chosen][1].get<float>());
  }
  const std::vector<std::string> export_names = {"after_2.glb", "after_4.glb"};
  std::vector<std::string> exported;
  for (const std::string& name : export_names) {
    exported.push_back(read(plan.exports / name));
    ASSERT_FALSE(exported.back().empty()) << name;
    const auto loaded = posable::scene::load_model((plan.exports / name).string());
    ASSERT_TRUE(loaded.ok()) << loaded.error;
  }
  fs::remove_all(plan.exports);
  fs::create_directories(plan.exports);

  json first = json::parse(states.front());
  first.erase("placement");
  const std::string unplaced = first.dump();

  // Kill a complete run at random moments, in one folder that keeps what each run left.
  int rounds = 10;
  if (const char* r = std::getenv("POSABLE_KILL_ROUNDS")) rounds = std::max(1, std::atoi(r));
  std::mt19937 rng(20240613);
  // From a little before the first save to just after the run would end.
  std::uniform_real_distribution<double> when(0.7 * start_seconds, 1.05 * full_seconds);
  const fs::path out = root / "killed";
  fs::create_directories(out);
  const fs::path full_script = root / ("script_" + std::to_string(gestures) + ".txt");
  std::ofstream(root / "resume.txt") << hold;
  int states_seen = 0;
  for (int round = 0; round < rounds; ++round) {
    const double after = when(rng);
    SCOPED_TRACE("round " + std::to_string(round) + ", killed after " + std::to_string(after) +
                 " s");
    const pid_t pid = start(out, full_script, plan.frames(gestures), false);
    std::this_thread::sleep_for(std::chrono::duration<double>(after));
    ::kill(pid, SIGKILL);
    finish(pid);

    // The state is absent (before the first save ever) or, whole, one the complete run passes
    // through.
    int k = -1;
    if (fs::exists(out / "session.json")) {
      const std::string text = read(out / "session.json");
      const std::string now = editing_state(text);
      ASSERT_FALSE(now.empty()) << "session.json is not whole:\n" << text;
      for (std::size_t s = 0; s < states.size(); ++s) {
        if (now == states[s]) k = static_cast<int>(s);
      }
      // Saved once the model was open and rigged but before it first stood on the ground: the
      // state before any gesture, without a placement, and --resume stands it as the first run did.
      if (now == unplaced) k = 0;
      ASSERT_GE(k, 0) << "session.json is no state of the complete run:\n" << now;
      ++states_seen;
    }
    // Exports that exist are whole.
    for (std::size_t e = 0; e < export_names.size(); ++e) {
      const fs::path p = plan.exports / export_names[e];
      if (fs::exists(p)) {
        EXPECT_EQ(read(p), exported[e]) << export_names[e] << " is not whole";
      }
    }
    // Nothing but hidden temporaries besides the outputs.
    for (const fs::path& dir : {out, plan.exports}) {
      for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        const bool known = name == "session.json" || name == "frames.json" || name[0] == '.' ||
                           name.ends_with(".glb");
        EXPECT_TRUE(known) << "left behind: " << entry.path();
      }
    }
    if (fs::exists(out / "frames.json")) {
      EXPECT_TRUE(json::parse(read(out / "frames.json"), nullptr, false).is_array());
    }
    if (k < 0) {
      std::cout << "  round " << round << ": killed after " << after << " s, before any save\n";
      continue;
    }
    // --resume restores the last completed gesture: the handles stand where the complete run's
    // did after gesture k.
    const fs::path resumed = root / "resumed";
    fs::remove_all(resumed);
    fs::create_directories(resumed);
    fs::copy_file(out / "session.json", resumed / "session.json");
    ASSERT_EQ(run(resumed, root / "resume.txt", 1, true), 0) << read(root / "resumed.log");
    const json back = handles_of_last_frame(resumed);
    const json& expected = shown[static_cast<std::size_t>(k)];
    ASSERT_EQ(back.size(), expected.size()) << "after gesture " << k;
    for (std::size_t j = 0; j < back.size(); ++j) {
      EXPECT_NEAR(back[j][0].get<float>(), expected[j][0].get<float>(), 0.5f) << "handle " << j;
      EXPECT_NEAR(back[j][1].get<float>(), expected[j][1].get<float>(), 0.5f) << "handle " << j;
    }
    std::cout << "  round " << round << ": killed after " << after << " s, state after gesture "
              << k << ", resumed\n";
  }
  EXPECT_GT(states_seen, 0) << "no kill came after the first save";
  fs::remove_all(root);
}

}  // namespace
