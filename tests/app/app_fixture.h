#pragma once
// Runs the app core as a platform would: an offscreen GL context, a host with the tests' own
// camera and temporary folders, and frames with a chosen view.

#include <app/app.h>
#include <gtest/gtest.h>
#include <render/offscreen.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "scripted_source.h"

namespace posable::test {

inline std::filesystem::path fresh_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("posable_app_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct AppRun {
  std::unique_ptr<render::OffscreenContext> context;
  std::unique_ptr<app::App> app;
  std::filesystem::path dir;
  app::FrameInput input;
  ScriptedSource* source = nullptr;  // owned by the app
  double time = 0.0;

  /// Creates the app over a camera orbiting the table; false (with a test failure) when it can't.
  bool start(const std::string& name, glm::ivec2 view = {640, 480}, app::Options options = {},
             bool keep_dir = false) {
    std::string error;
    context = render::OffscreenContext::create(render::ContextApi::Gles3, error);
    if (!context) {
      ADD_FAILURE() << error;
      return false;
    }
    if (!keep_dir) {
      dir = fresh_dir(name);
    } else {
      dir = std::filesystem::temp_directory_path() /
            ("posable_app_" + std::to_string(getpid()) + "_" + name);
    }
    app::Host host;
    auto camera = std::make_unique<ScriptedSource>(ScriptedSource::orbit(3000, 0.55f, 0.2f),
                                                   glm::vec3(0.1f, 0.0f, -0.05f));
    source = camera.get();
    host.source = std::move(camera);
    host.get_proc = &render::OffscreenContext::get_proc_address;
    host.asset_dir = POSABLE_ASSETS;
    host.state_dir = (dir / "state").string();
    host.export_dir = (dir / "exports").string();
    std::filesystem::create_directories(host.export_dir);
    if (options.handles == 24) options.handles = 12;
    app = app::App::create(std::move(host), options, error);
    if (!app) {
      ADD_FAILURE() << error;
      return false;
    }
    input.view_size = view;
    input.pixels_per_mm = 6.0f;
    input.show_ui = false;
    if (std::string e = app->renderer()->bind_offscreen(view); !e.empty()) {
      ADD_FAILURE() << e;
      return false;
    }
    return true;
  }

  void frame() {
    time += 1.0 / 30.0;
    input.time = time;
    app->frame(input);
  }

  /// Frames until the rig is in (and the file work done), at most `limit` seconds.
  bool settle(double limit = 120.0) {
    const bool idle = app->session().wait_for_rig(limit);
    app->session().io().wait_idle();
    frame();
    return idle && app->session().rigged();
  }

  /// The panel control whose label is `label`, or null.
  const app::UiControl* control(const std::string& label) const {
    for (const app::UiControl& c : app->report().ui_controls) {
      if (c.label == label) return &c;
    }
    return nullptr;
  }

  /// A tap (press, then release in the next frame) at a view pixel.
  void tap(glm::vec2 at, std::int64_t id = 1) {
    app->touch({id, posing::TouchPhase::Began, at, time});
    frame();
    app->touch({id, posing::TouchPhase::Ended, at, time});
    frame();
  }
};

inline glm::vec2 centre(const glm::vec4& r) { return {0.5f * (r.x + r.z), 0.5f * (r.y + r.w)}; }

}  // namespace posable::test
