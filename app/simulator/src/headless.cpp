// The headless simulator: the same Desktop and frame loop in an offscreen EGL context.
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include <editor/session_file.h>
#include <render/offscreen.h>
#include <simulator/desktop.h>
#include <simulator/script.h>

namespace posable::simulator {
namespace {

int fail(const std::string& message, int status = 1) {
  std::fprintf(stderr, "posable: %s\n", message.c_str());
  return status;
}

nlohmann::json frame_json(int f, const app::FrameReport& r) {
  nlohmann::json handles = nlohmann::json::array();
  for (const glm::vec2& p : r.handle_pixels) handles.push_back({p.x, p.y});
  nlohmann::json controls = nlohmann::json::array();
  for (const app::UiControl& c : r.ui_controls) {
    controls.push_back({{"label", c.label}, {"rect", {c.rect.x, c.rect.y, c.rect.z, c.rect.w}}});
  }
  return {{"frame", f},
          {"source_frame", r.source_frame},
          {"replay_seconds", r.replay_seconds},
          {"tracking", r.tracking},
          {"rigged", r.rigged},
          {"selected", r.selected},
          {"selected_pixel", {r.selected_pixel.x, r.selected_pixel.y}},
          {"pose_version", r.pose_version},
          {"handles", handles},
          {"model_rect", {r.model_rect.x, r.model_rect.y, r.model_rect.z, r.model_rect.w}},
          {"model_shown", r.model_shown},
          {"ui_controls", controls},
          {"cpu_ms", r.draw_ms}};
}

}  // namespace

int run_headless(const Config& config) {
  std::vector<ScriptLine> script;
  if (!config.script.empty()) {
    if (std::string error = read_script(config.script, script); !error.empty()) {
      return fail(error, 2);
    }
  }
  std::string error;
  auto context = render::OffscreenContext::create(render::ContextApi::Gles3, error);
  if (!context) return fail("no offscreen GL context: " + error);
  std::unique_ptr<Desktop> desktop =
      Desktop::create(config, &render::OffscreenContext::get_proc_address, error);
  if (!desktop) return fail(error);
  app::App& app = desktop->app();
  if (std::string e = app.renderer()->bind_offscreen(config.size); !e.empty()) return fail(e);
  if (!config.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(config.out, ec);
  }
  // Headless runs are reproducible: the rig is in before the first frame and after every change.
  auto settle = [&app] {
    const bool idle = app.session().wait_for_rig(300.0);
    app.session().io().wait_idle();
    return idle;
  };
  if (!settle()) return fail("rigging did not finish");
  if (!app.session().has_model()) return fail(app.session().rig_status().message);

  nlohmann::json frames = nlohmann::json::array();
  std::size_t next = 0;
  int status = 0;
  std::vector<std::uint8_t> rgba;
  for (int f = 0; f < config.frames; ++f) {
    for (; next < script.size() && script[next].frame <= f; ++next) {
      const ScriptLine& line = script[next];
      if (line.touch) {
        app.touch(*line.touch);
        continue;
      }
      if (std::string e = app.command(line.command); !e.empty()) {
        std::fprintf(stderr, "posable: %s:%d: %s\n", config.script.c_str(), line.line, e.c_str());
        status = 3;
      }
      if (std::holds_alternative<app::command::SetHandleCount>(line.command) ||
          std::holds_alternative<app::command::Commit>(line.command) ||
          std::holds_alternative<app::command::OpenModel>(line.command)) {
        settle();
      }
    }
    app::FrameInput input = config.phone ? phone_input(config.size) : app::FrameInput{};
    input.view_size = config.size;
    input.time = f / 30.0;
    input.show_ui = config.ui;
    desktop->frame(input, {});
    // What a frame asked of the I/O thread (exports, screenshots, saves) is done before the next.
    app.session().io().wait_idle();
    frames.push_back(frame_json(f, app.report()));
    const bool last = f + 1 == config.frames;
    if ((config.save_frames && !config.out.empty()) || (last && !config.screenshot.empty())) {
      if (std::string e = app.renderer()->read_offscreen(rgba); !e.empty()) return fail(e);
      if (config.save_frames && !config.out.empty()) {
        char name[32];
        std::snprintf(name, sizeof(name), "frame_%04d.png", f);
        const std::string path = (std::filesystem::path(config.out) / name).string();
        if (std::string e = render::write_png(path, rgba, config.size.x, config.size.y);
            !e.empty()) {
          return fail(e);
        }
      }
      if (last && !config.screenshot.empty()) {
        if (std::string e =
                render::write_png(config.screenshot, rgba, config.size.x, config.size.y);
            !e.empty()) {
          return fail(e);
        }
      }
    }
  }
  if (!config.out.empty()) {
    const std::string path = (std::filesystem::path(config.out) / "frames.json").string();
    if (std::string e = editor::write_file_atomic(path, frames.dump(1) + "\n"); !e.empty()) {
      return fail(e);
    }
  }
  if (!app.message().empty()) std::printf("posable: %s\n", app.message().c_str());
  app.shutdown();
  return status;
}

}  // namespace posable::simulator
