// Frame time of the app core's frame loop through the simulator (camera frame, rig and file
// results, posing, drawing, GPU finish) at 1280x720 over the bundled T-rex and session,
// offscreen. Prints medians; target 16.7 ms. One case keeps a save waiting on a held I/O thread
// while every frame asks for another, to show that the frame loop never waits on a file.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <string>
#include <vector>

#include <render/offscreen.h>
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
  app.shutdown();
  return 0;
}
