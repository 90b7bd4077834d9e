// Frame time of the app core's frame loop through the simulator (camera frame, rig and file
// results, posing, drawing, GPU finish) at 1280x720 over the bundled T-rex and session,
// offscreen. Prints medians; target 16.7 ms. One case keeps a save waiting on a held I/O thread
// while every frame asks for another, to show that the frame loop never waits on a file.
//
// A second table re-rigs a textured model (the fox with a 4096x4096 texture, as scans carry) at
// one handle count after another, as the slider does: the time from the new count to the rig in
// use, the frame that then draws it, and the process's peak memory.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <render/offscreen.h>
#include <scene/export.h>
#include <scene/import.h>
#include <simulator/desktop.h>

using namespace posable;

namespace {

struct Row {
  const char* name;
  double median_ms;
  double p90_ms;
};

enum class Case { Still, Drag, Panel, SavePending };

Row measure(const char* name, simulator::Desktop& desktop, int frames, bool playing, Case what) {
  app::App& app = desktop.app();
  if (playing) {
    (void)app.command(app::command::Play{});
  } else {
    (void)app.command(app::command::Pause{});
  }
  app::FrameInput input;
  input.view_size = {1280, 720};
  input.show_ui = what == Case::Panel;
  std::promise<void> release;
  if (what == Case::SavePending) {
    std::shared_future<void> gate = release.get_future().share();
    app.session().io().post([gate]() -> editor::IoWorker::Completion {
      gate.wait();
      return nullptr;
    });
  }
  std::vector<double> ms;
  glm::vec2 at(0.0f);
  for (int f = 0; f < frames + 10; ++f) {
    input.time = f / 60.0;
    if (what == Case::Drag && f == 0 && !app.report().handle_pixels.empty()) {
      at = app.report().handle_pixels.back();
      app.touch({1, posing::TouchPhase::Began, at, input.time});
    } else if (what == Case::Drag && f > 0) {
      app.touch({1, posing::TouchPhase::Moved, at + glm::vec2(float(f % 40), 0.0f), input.time});
    } else if (what == Case::SavePending) {
      editor::Placement placement = app.session().placement();
      placement.yaw += 0.001f;  // every change asks for an autosave
      app.session().set_placement(placement);
    }
    const auto start = std::chrono::steady_clock::now();
    desktop.frame(input, {});
    app.renderer()->finish();
    const double t =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (f >= 10) ms.push_back(t);
  }
  if (what == Case::Drag) app.touch({1, posing::TouchPhase::Ended, at, input.time});
  if (what == Case::SavePending) {
    release.set_value();
    app.session().io().wait_idle();
  }
  std::sort(ms.begin(), ms.end());
  return {name, ms[ms.size() / 2], ms[ms.size() * 9 / 10]};
}

// The process's peak resident memory so far, in MB (0 where /proc is not there).
double peak_mb() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0.0;
  char line[256];
  double kb = 0.0;
  while (std::fgets(line, sizeof line, f)) {
    if (std::sscanf(line, "VmHWM: %lf kB", &kb) == 1) break;
  }
  std::fclose(f);
  return kb / 1024.0;
}

// The fox with its texture replaced by a 4096x4096 one, written to `path`.
std::string write_textured_fox(const std::string& path) {
  scene::LoadResult fox = scene::load_model(POSABLE_TEST_DATA "/meshes/fox.glb");
  if (!fox.ok()) return fox.error;
  if (fox.model.images.empty()) return "the fox has no image";
  scene::Image& image = fox.model.images[0];
  image.width = image.height = 4096;
  image.encoded.clear();
  image.mime_type.clear();
  std::vector<std::uint8_t> rgba(std::size_t{4096} * 4096 * 4);
  std::uint32_t noise = 12345;
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    noise = noise * 1664525u + 1013904223u;
    const std::size_t x = (i / 4) % 4096;
    const std::size_t y = (i / 4) / 4096;
    rgba[i] = static_cast<std::uint8_t>(x / 16 + (noise >> 29));
    rgba[i + 1] = static_cast<std::uint8_t>(y / 16 + (noise >> 30));
    rgba[i + 2] = static_cast<std::uint8_t>((x + y) / 32);
    rgba[i + 3] = 255;
  }
  image.rgba = std::move(rgba);
  for (scene::Mesh& mesh : fox.model.meshes) {
    mesh.joints.clear();
    mesh.weights.clear();
    mesh.joints_1.clear();
    mesh.weights_1.clear();
  }
  fox.model.skeleton = {};
  const posable::Status saved = scene::save_glb(fox.model, path);
  return saved.ok() ? std::string() : saved.message();
}

// Re-rigs the textured fox at counts 10, 11, 10, 11, ... (a slider moving back and forth).
int textured_rerigs(simulator::Desktop& desktop, int rigs) {
  const std::string path = "/tmp/posable_bench_fox_4k.glb";
  if (std::string e = write_textured_fox(path); !e.empty()) {
    std::fprintf(stderr, "simulator_bench: %s\n", e.c_str());
    return 1;
  }
  app::App& app = desktop.app();
  editor::EditingSession& session = app.session();
  app::FrameInput input;
  input.view_size = {1280, 720};
  const auto frame = [&] {
    const auto start = std::chrono::steady_clock::now();
    desktop.frame(input, {});
    app.renderer()->finish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
  };
  // Opening it: the file read, the first rig, and its texture decoded (each open a fresh one).
  std::vector<double> open_ms;
  std::vector<double> open_rigged_ms;
  for (int r = 0; r < 5; ++r) {
    const auto start = std::chrono::steady_clock::now();
    if (std::string e = session.load_model(path, 10); !e.empty()) {
      std::fprintf(stderr, "simulator_bench: %s\n", e.c_str());
      return 1;
    }
    while (!session.rigged()) {
      session.poll();
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    open_rigged_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    session.wait_for_rig(300.0);
    open_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
  }
  frame();
  std::vector<double> rig_ms;
  std::vector<double> frame_ms;
  for (int r = 0; r < rigs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    session.set_handle_count(r % 2 == 0 ? 11 : 10);
    session.wait_for_rig(300.0);
    rig_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    frame_ms.push_back(frame());
  }
  std::sort(rig_ms.begin(), rig_ms.end());
  std::sort(frame_ms.begin(), frame_ms.end());
  std::printf(
      "\nre-rig of the fox (%d vertices) with a 4096x4096 texture, counts 10 and 11 in "
      "turn, %d rigs\n",
      static_cast<int>(session.model().vertex_count()), rigs);
  std::sort(open_ms.begin(), open_ms.end());
  std::sort(open_rigged_ms.begin(), open_rigged_ms.end());
  std::printf("%-36s %10s %10s\n", "step", "median ms", "p90 ms");
  std::printf("%-36s %10.2f %10.2f\n", "open to the first rig in use", open_rigged_ms[2],
              open_rigged_ms[4]);
  std::printf("%-36s %10.2f %10.2f\n", "open to rigged and textured", open_ms[2], open_ms[4]);
  std::printf("%-36s %10.2f %10.2f\n", "new count to the rig in use", rig_ms[rig_ms.size() / 2],
              rig_ms[rig_ms.size() * 9 / 10]);
  std::printf("%-36s %10.2f %10.2f\n", "the frame that draws it first",
              frame_ms[frame_ms.size() / 2], frame_ms[frame_ms.size() * 9 / 10]);
  std::printf("peak memory of the process: %.0f MB\n", peak_mb());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 120;
  std::string error;
  auto context = render::OffscreenContext::create(render::ContextApi::Gles3, error);
  if (!context) {
    std::fprintf(stderr, "simulator_bench: %s\n", error.c_str());
    return 1;
  }
  simulator::Config config;
  const char* args[] = {"posable", "--headless", "--frames", "1", "--out", "/tmp/posable_bench"};
  if (std::string e = simulator::parse_command_line(6, args, config); !e.empty()) {
    std::fprintf(stderr, "%s", e.c_str());
    return 1;
  }
  auto desktop =
      simulator::Desktop::create(config, &render::OffscreenContext::get_proc_address, error);
  if (!desktop) {
    std::fprintf(stderr, "simulator_bench: %s\n", error.c_str());
    return 1;
  }
  app::App& app = desktop->app();
  app.renderer()->bind_offscreen({1280, 720});
  app.session().wait_for_rig(300.0);
  (void)app.command(app::command::Seek{1.0});

  std::vector<Row> rows;
  rows.push_back(measure("paused frame", *desktop, frames, false, Case::Still));
  rows.push_back(measure("paused frame, dragging", *desktop, frames, false, Case::Drag));
  rows.push_back(measure("paused frame, with panel", *desktop, frames, false, Case::Panel));
  rows.push_back(measure("paused, save pending", *desktop, frames, false, Case::SavePending));
  rows.push_back(measure("replay playing (decode)", *desktop, frames, true, Case::Still));
  std::printf("simulator frame loop, 1280x720, %s, %d handles, %d frames each\n",
              app.session().model_path().c_str(), app.session().handle_count(), frames);
  std::printf("%-28s %10s %10s %8s\n", "case", "median ms", "p90 ms", "fps");
  for (const Row& r : rows) {
    std::printf("%-28s %10.2f %10.2f %8.1f\n", r.name, r.median_ms, r.p90_ms, 1000.0 / r.median_ms);
  }
  const int textured = textured_rerigs(*desktop, 15);
  app.shutdown();
  return textured;
}
