// The iOS lifecycle: UIKit's calls in the order a phone makes them, checked against what the core
// and the ARKit session need (no GL in the background, saving before the app may be killed).
#include <gtest/gtest.h>
#include <mobile/ios_lifecycle.h>

#include <string>
#include <vector>

#include "lifecycle_world.h"

using namespace posable;
using mobile::Action;
using mobile::IosLifecycle;
using mobile::Steps;

namespace {

struct Iphone {
  IosLifecycle machine;
  test::Ledger ledger;
  bool active = false;

  explicit Iphone(bool world_tracking = true) : machine(world_tracking) {}

  void run(const Steps& steps) {
    for (const mobile::Step& step : steps) {
      ledger.record(step);
      switch (step.action) {
        case Action::MakeContext:
          ledger.context = true;
          run(machine.context_made(true));
          break;
        case Action::CreateApp:
          ledger.app = ledger.renderer = true;
          ledger.app_paused = !active;
          run(machine.app_ready(true));
          break;
        case Action::CreateSession:
          ledger.session = true;
          run(machine.session_created(true));
          break;
        case Action::ResumeSession:
          ledger.session_running = true;
          break;
        default:
          break;
      }
    }
  }
  // The order UIKit launches an app in.
  void launch() {
    run(machine.view_loaded());
    run(machine.view_appeared());
    active = true;
    run(machine.became_active());
  }
  void home() {
    active = false;
    run(machine.resigning_active());
    run(machine.entered_background());
  }
  void back() {
    run(machine.entering_foreground());
    active = true;
    run(machine.became_active());
  }
};

}  // namespace

TEST(IosLifecycle, LaunchMakesTheContextTheAppAndRunsArkitOnceOnScreenAndActive) {
  Iphone phone;
  phone.launch();
  EXPECT_EQ(phone.ledger.log,
            (std::vector<std::string>{"make_context", "create_app", "create_session",
                                      "attach_source", "resume_app", "resume_session"}));
  EXPECT_TRUE(phone.machine.drawing());
  EXPECT_TRUE(phone.machine.session_running());
}

TEST(IosLifecycle, TheHomeScreenSavesFirstThenStopsDrawingAndArkit) {
  Iphone phone;
  phone.launch();
  phone.ledger.clear();
  phone.active = false;
  phone.run(phone.machine.resigning_active());
  EXPECT_EQ(phone.ledger.log, (std::vector<std::string>{"pause_app"}));
  EXPECT_TRUE(phone.machine.drawing());  // still on screen: a banner, the control centre
  phone.run(phone.machine.entered_background());
  EXPECT_FALSE(phone.machine.drawing());  // no GL in the background
  EXPECT_EQ(phone.ledger.log, (std::vector<std::string>{"pause_app", "pause_session"}));
  phone.ledger.clear();
  phone.back();
  EXPECT_EQ(phone.ledger.log, (std::vector<std::string>{"resume_app", "resume_session"}));
  EXPECT_TRUE(phone.machine.drawing());
  EXPECT_EQ(phone.ledger.apps_created, 1);
}

TEST(IosLifecycle, ANotificationBannerKeepsArkitRunning) {
  Iphone phone;
  phone.launch();
  phone.ledger.clear();
  phone.active = false;
  phone.run(phone.machine.resigning_active());
  phone.active = true;
  phone.run(phone.machine.became_active());
  EXPECT_EQ(phone.ledger.log, (std::vector<std::string>{"pause_app", "resume_app"}));
  EXPECT_TRUE(phone.machine.session_running());
}

TEST(IosLifecycle, ACoveringViewPausesArkitAndACameraRefusalIsToldAndRetried) {
  Iphone phone;
  phone.launch();
  phone.ledger.clear();
  phone.run(phone.machine.view_disappearing());
  EXPECT_FALSE(phone.machine.drawing());
  EXPECT_EQ(phone.ledger.log, (std::vector<std::string>{"pause_session"}));
  phone.run(phone.machine.view_appeared());
  EXPECT_TRUE(phone.machine.session_running());

  phone.run(phone.machine.session_failed("the camera is not allowed"));
  EXPECT_FALSE(phone.machine.session_running());
  ASSERT_EQ(phone.ledger.messages.size(), 1u);
  phone.ledger.session_running = false;  // ARKit stopped it
  phone.run(phone.machine.view_disappearing());
  phone.run(phone.machine.view_appeared());
  EXPECT_FALSE(phone.machine.session_running());  // not before the next activation
  phone.home();
  phone.back();
  EXPECT_TRUE(phone.machine.session_running());
}

TEST(IosLifecycle, WithoutWorldTrackingTheAppRunsOverAStillCamera) {
  Iphone phone(false);
  phone.launch();
  EXPECT_FALSE(phone.ledger.did("create_session"));
  EXPECT_EQ(phone.ledger.messages.size(), 1u);
  EXPECT_TRUE(phone.machine.drawing());
  phone.home();
  phone.back();
  EXPECT_FALSE(phone.ledger.did("resume_session"));
}

TEST(IosLifecycle, TerminationEndsAppThenSessionThenContextOnce) {
  Iphone phone;
  phone.launch();
  phone.ledger.clear();
  phone.active = false;
  phone.run(phone.machine.resigning_active());
  phone.run(phone.machine.terminating());
  EXPECT_EQ(phone.ledger.log, (std::vector<std::string>{"pause_app", "pause_session", "shutdown",
                                                        "destroy_session", "drop_context"}));
  phone.run(phone.machine.terminating());
  phone.run(phone.machine.became_active());
  EXPECT_EQ(phone.ledger.count("shutdown"), 1);
  EXPECT_FALSE(phone.machine.drawing());
}
