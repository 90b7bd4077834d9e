#pragma once
// A scripted phone for the lifecycle tests: it carries out the machine's steps as a shell would,
// answers them from a description of the device, and keeps a log of what was done and checks of
// the order the core and the AR session need.
#include <gtest/gtest.h>
#include <mobile/lifecycle_step.h>

#include <string>
#include <vector>

namespace posable::test {

// What the core and the session would see, and the rules they need kept.
struct Ledger {
  std::vector<std::string> log;  // every action's name, in order
  std::vector<std::string> messages;
  bool context = false;
  bool app = false;
  bool renderer = false;
  bool app_paused = false;
  int apps_created = 0;
  bool session = false;
  bool session_running = false;
  bool source = false;
  bool texture = false;

  void record(const mobile::Step& step) {
    using mobile::Action;
    log.emplace_back(mobile::to_string(step.action));
    switch (step.action) {
      case Action::MakeContext:
        EXPECT_FALSE(context) << "a second context";
        break;
      case Action::DropContext:
        EXPECT_FALSE(renderer) << "context dropped under a live renderer";
        context = false;
        texture = false;
        break;
      case Action::CreateApp:
        EXPECT_TRUE(context);
        EXPECT_FALSE(app);
        ++apps_created;
        break;
      case Action::SurfaceCreated:
        EXPECT_TRUE(context && app && !renderer);
        break;
      case Action::SurfaceLost:
        EXPECT_TRUE(app && renderer && context);
        renderer = false;
        break;
      case Action::PauseApp:
        EXPECT_TRUE(app && !app_paused);
        app_paused = true;
        break;
      case Action::ResumeApp:
        EXPECT_TRUE(app && app_paused);
        app_paused = false;
        break;
      case Action::Shutdown:
        EXPECT_TRUE(app);
        app = false;
        renderer = false;
        source = false;
        break;
      case Action::CreateSession:
        EXPECT_FALSE(session);
        break;
      case Action::AttachSource:
        EXPECT_TRUE(app && session && !source);
        source = true;
        break;
      case Action::BindCameraTexture:
        EXPECT_TRUE(context && session);
        texture = true;
        break;
      case Action::ResumeSession:
        EXPECT_TRUE(session && !session_running);
        break;
      case Action::PauseSession:
        EXPECT_TRUE(session && session_running);
        session_running = false;
        break;
      case Action::DestroySession:
        EXPECT_TRUE(session && !source && !session_running) << "session destroyed under its camera";
        session = false;
        break;
      case Action::ShowMessage:
        messages.push_back(step.message);
        break;
      default:
        break;
    }
  }

  [[nodiscard]] bool did(const std::string& action) const {
    return std::find(log.begin(), log.end(), action) != log.end();
  }
  [[nodiscard]] int count(const std::string& action) const {
    return static_cast<int>(std::count(log.begin(), log.end(), action));
  }
  // The log from here on only.
  void clear() { log.clear(); }
};

}  // namespace posable::test
