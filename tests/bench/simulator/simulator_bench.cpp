// Frame time of the simulator's frame loop (camera frame, rig poll, posing, drawing, GPU finish)
// at 1280x720 over the bundled T-rex and session, offscreen. Prints medians; target 16.7 ms.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <render/offscreen.h>
#include <simulator/app.h>

using namespace posable;

namespace {

struct Row {
  const char* name;
  double median_ms;
  double p90_ms;
};

Row measure(const char* name, simulator::App& app, int frames, bool playing, bool drag) {
  app.command(playing ? "play" : "pause", "", 0, false, {});
  simulator::FrameInput input;
  input.view_size = {1280, 720};
  std::vector<double> ms;
  glm::vec2 at(0.0f);
  for (int f = 0; f < frames + 10; ++f) {
    input.time = f / 60.0;
    if (drag && f == 0 && !app.report().handle_pixels.empty()) {
      at = app.report().handle_pixels.back();
      app.touch({1, posing::TouchPhase::Began, at, input.time});
    } else if (drag && f > 0) {
      app.touch({1, posing::TouchPhase::Moved, at + glm::vec2(float(f % 40), 0.0f), input.time});
    }
    const auto start = std::chrono::steady_clock::now();
    app.frame(input);
    app.renderer().finish();
    const double t =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (f >= 10) ms.push_back(t);
  }
  if (drag) app.touch({1, posing::TouchPhase::Ended, at, input.time});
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
  auto app = simulator::App::create(config, &render::OffscreenContext::get_proc_address, error);
  if (!app) {
    std::fprintf(stderr, "simulator_bench: %s\n", error.c_str());
    return 1;
  }
  app->set_stepping(true);
  app->renderer().bind_offscreen({1280, 720});
  app->session().wait_for_rig(300.0);
  app->command("seek", "", 1.0, false, {});

  std::vector<Row> rows;
  rows.push_back(measure("paused frame", *app, frames, false, false));
  rows.push_back(measure("paused frame, dragging", *app, frames, false, true));
  rows.push_back(measure("replay playing (decode)", *app, frames, true, false));
  std::printf("simulator frame loop, 1280x720, %s, %d handles, %d frames each\n",
              app->session().model_path().c_str(), app->session().handle_count(), frames);
  std::printf("%-28s %10s %10s %8s\n", "case", "median ms", "p90 ms", "fps");
  for (const Row& r : rows) {
    std::printf("%-28s %10.2f %10.2f %8.1f\n", r.name, r.median_ms, r.p90_ms, 1000.0 / r.median_ms);
  }
  app->shutdown();
  return 0;
}
