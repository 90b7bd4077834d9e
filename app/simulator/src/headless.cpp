// The headless simulator: the same App and frame loop in an offscreen EGL context.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include <editor/session_file.h>
#include <render/offscreen.h>
#include <simulator/app.h>
#include <simulator/script.h>

namespace posable::simulator {

int run_headless(const Config& config) {
  std::vector<ScriptCommand> script;
  if (!config.script.empty()) {
    if (std::string error = read_script(config.script, script); !error.empty()) {
      std::fprintf(stderr, "posable: %s\n", error.c_str());
      return 2;
    }
  }
  std::string error;
  auto context = render::OffscreenContext::create(render::ContextApi::Gles3, error);
  if (!context) {
    std::fprintf(stderr, "posable: no offscreen GL context: %s\n", error.c_str());
    return 1;
  }
  std::unique_ptr<App> app = App::create(config, &render::OffscreenContext::get_proc_address,
                                         error);
  if (!app) {
    std::fprintf(stderr, "posable: %s\n", error.c_str());
    return 1;
  }
  if (std::string e = app->renderer().bind_offscreen(config.size); !e.empty()) {
    std::fprintf(stderr, "posable: %s\n", e.c_str());
    return 1;
  }
  if (!config.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(config.out, ec);
  }
  // Headless runs are reproducible: the rig is in before the first frame and after every change.
  if (!app->session().wait_for_rig(300.0)) {
    std::fprintf(stderr, "posable: rigging did not finish\n");
    return 1;
  }

  nlohmann::json frames = nlohmann::json::array();
  std::size_t next = 0;
  int status = 0;
  std::vector<std::uint8_t> rgba;
  for (int f = 0; f < config.frames; ++f) {
    for (; next < script.size() && script[next].frame <= f; ++next) {
      const ScriptCommand& c = script[next];
      if (c.verb == "down" || c.verb == "move" || c.verb == "up" || c.verb == "cancel") {
        const posing::TouchPhase phase = c.verb == "down"   ? posing::TouchPhase::Began
                                         : c.verb == "move" ? posing::TouchPhase::Moved
                                         : c.verb == "up"   ? posing::TouchPhase::Ended
                                                            : posing::TouchPhase::Cancelled;
        app->touch({c.id, phase, c.position, f / 30.0});
        continue;
      }
      if (std::string e = app->command(c.verb, c.text, c.number, c.flag, c.position); !e.empty()) {
        std::fprintf(stderr, "posable: %s:%d: %s\n", config.script.c_str(), c.line, e.c_str());
        status = 3;
      }
      if (c.verb == "handles" || c.verb == "commit") app->session().wait_for_rig(300.0);
    }
    FrameInput input;
    input.view_size = config.size;
    input.time = f / 30.0;
    app->frame(input);
    const FrameReport& r = app->report();
    nlohmann::json handles = nlohmann::json::array();
    for (const glm::vec2& p : r.handle_pixels) handles.push_back({p.x, p.y});
    frames.push_back({{"frame", f},
                      {"source_frame", r.source_frame},
                      {"replay_seconds", r.replay_seconds},
                      {"tracking", r.tracking},
                      {"rigged", r.rigged},
                      {"selected", r.selected},
                      {"selected_pixel", {r.selected_pixel.x, r.selected_pixel.y}},
                      {"pose_version", r.pose_version},
                      {"handles", handles},
                      {"cpu_ms", r.draw_ms}});
    const bool last = f + 1 == config.frames;
    if ((config.save_frames && !config.out.empty()) || (last && !config.screenshot.empty())) {
      if (std::string e = app->renderer().read_offscreen(rgba); !e.empty()) {
        std::fprintf(stderr, "posable: %s\n", e.c_str());
        return 1;
      }
      if (config.save_frames && !config.out.empty()) {
        char name[32];
        std::snprintf(name, sizeof(name), "frame_%04d.png", f);
        const std::string path = (std::filesystem::path(config.out) / name).string();
        if (std::string e = render::write_png(path, rgba, config.size.x, config.size.y);
            !e.empty()) {
          std::fprintf(stderr, "posable: %s\n", e.c_str());
          return 1;
        }
      }
      if (last && !config.screenshot.empty()) {
        if (std::string e =
                render::write_png(config.screenshot, rgba, config.size.x, config.size.y);
            !e.empty()) {
          std::fprintf(stderr, "posable: %s\n", e.c_str());
          return 1;
        }
      }
    }
  }
  if (!config.out.empty()) {
    const std::string path = (std::filesystem::path(config.out) / "frames.json").string();
    if (std::string e = editor::write_file_atomic(path, frames.dump(1) + "\n"); !e.empty()) {
      std::fprintf(stderr, "posable: %s\n", e.c_str());
      return 1;
    }
  }
  if (!app->message().empty()) std::printf("posable: %s\n", app->message().c_str());
  app->shutdown();
  return status;
}

}  // namespace posable::simulator
