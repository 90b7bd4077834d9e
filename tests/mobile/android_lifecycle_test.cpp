// The Android lifecycle: the glue's commands, the permission and ARCore's install round trips in
// the order a phone delivers them, checked against what the core and the session need.
#include <gtest/gtest.h>
#include <mobile/android_lifecycle.h>

#include <string>
#include <vector>

#include "lifecycle_world.h"

using namespace posable;
using mobile::Action;
using mobile::AndroidLifecycle;
using mobile::ArcoreCheck;
using mobile::ArOffReason;
using mobile::ArStage;
using mobile::InstallOutcome;
using mobile::Steps;

namespace {

// A phone as the tests describe it; answers every step at once, as the real shell does, except
// the permission dialog and the install screen, which answer when the test says the person did.
struct Phone {
  AndroidLifecycle machine;
  test::Ledger ledger;
  bool permission = false;
  std::vector<ArcoreCheck> availability = {ArcoreCheck::Supported};  // the last repeats
  std::size_t checks = 0;
  bool installed = true;
  bool context_ok = true;
  bool app_ok = true;
  bool session_ok = true;
  bool camera_free = true;
  bool dialog_up = false;
  bool install_screen_up = false;
  int later = 0;  // CheckAvailabilityLater asked for

  explicit Phone(std::vector<std::uint8_t> saved = {}) : machine(saved) {}

  void run(const Steps& steps) {
    for (const mobile::Step& step : steps) {
      ledger.record(step);
      run(answer(step));
    }
  }

  Steps answer(const mobile::Step& step) {
    switch (step.action) {
      case Action::MakeContext:
        ledger.context = context_ok;
        return machine.context_made(context_ok, "no OpenGL ES 3.0");
      case Action::CreateApp:
        ledger.app = app_ok;
        ledger.renderer = app_ok;
        ledger.app_paused = app_ok && !resumed;
        return machine.app_ready(app_ok, "no renderer");
      case Action::SurfaceCreated:
        ledger.renderer = true;
        return machine.app_ready(true);
      case Action::CheckPermission:
        return machine.permission(permission);
      case Action::RequestPermission:
        dialog_up = true;
        return {};
      case Action::CheckAvailability: {
        const ArcoreCheck c = availability[std::min(checks, availability.size() - 1)];
        ++checks;
        return machine.availability(c);
      }
      case Action::CheckAvailabilityLater:
        ++later;
        return machine.availability(availability[std::min(checks++, availability.size() - 1)]);
      case Action::RequestInstall:
        install_screen_up = true;
        return machine.install(InstallOutcome::Requested);
      case Action::ConfirmInstall:
        return installed ? machine.install(InstallOutcome::Installed)
                         : machine.install(InstallOutcome::Failed,
                                           "Google Play Services for AR was not installed");
      case Action::CreateSession:
        ledger.session = session_ok;
        return machine.session_created(session_ok, "ARCore session: the camera is in use");
      case Action::ResumeSession:
        ledger.session_running = camera_free;
        return machine.session_resumed(camera_free, "ARCore resume: the camera is in use");
      default:
        return {};
    }
  }

  bool resumed = false;
  // The glue's commands.
  void launch() {
    run(machine.start());
    resumed = true;
    run(machine.resume());
    run(machine.window_created());
    run(machine.focus_changed(true));
  }
  void pause() {
    resumed = false;
    run(machine.pause());
  }
  void resume() {
    resumed = true;
    run(machine.resume());
  }
  // The person answers the permission dialog; the activity was paused under it.
  void answer_dialog(bool grant) {
    ASSERT_TRUE(dialog_up);
    dialog_up = false;
    pause();
    permission = grant;
    run(machine.permission(grant));
    resume();
  }
  // The install screen closes; the activity comes back.
  void close_install_screen(bool installed_now) {
    ASSERT_TRUE(install_screen_up);
    install_screen_up = false;
    installed = installed_now;
    pause();
    resume();
  }
  void to_background() {
    pause();
    run(machine.window_destroyed());
    run(machine.save_state());
    run(machine.stop());
  }
  void to_foreground() {
    run(machine.start());
    resume();
    run(machine.window_created());
  }
};

}  // namespace

TEST(AndroidLifecycle, FirstLaunchAsksForTheCameraThenRunsArcore) {
  Phone phone;
  phone.launch();
  // The app runs at once over a still camera while the dialog is up.
  EXPECT_TRUE(phone.ledger.app);
  EXPECT_TRUE(phone.machine.drawing());
  EXPECT_EQ(phone.machine.ar_stage(), ArStage::AskingPermission);
  EXPECT_TRUE(phone.ledger.did("request_permission"));
  EXPECT_TRUE(phone.ledger.did("hide_system_bars"));
  EXPECT_FALSE(phone.ledger.session);

  phone.answer_dialog(true);
  EXPECT_EQ(phone.machine.ar_stage(), ArStage::Ready);
  EXPECT_TRUE(phone.ledger.source);
  EXPECT_TRUE(phone.ledger.texture);
  EXPECT_TRUE(phone.ledger.session_running);
  EXPECT_TRUE(phone.machine.session_running());
  EXPECT_EQ(phone.ledger.apps_created, 1);
  EXPECT_TRUE(phone.ledger.messages.empty());
}

TEST(AndroidLifecycle, PauseAndResumeCarryTheSessionAndTheWindowCarriesTheContext) {
  Phone phone;
  phone.permission = true;
  phone.launch();
  ASSERT_TRUE(phone.ledger.session_running);
  phone.ledger.clear();

  phone.to_background();
  EXPECT_FALSE(phone.machine.drawing());
  EXPECT_EQ(phone.ledger.log,
            (std::vector<std::string>{"pause_app", "pause_session", "surface_lost", "drop_context",
                                      "save_state"}));
  phone.ledger.clear();

  phone.to_foreground();
  EXPECT_EQ(phone.ledger.log,
            (std::vector<std::string>{"resume_app", "resume_session", "make_context",
                                      "surface_created", "bind_camera_texture"}));
  EXPECT_TRUE(phone.machine.drawing());
  EXPECT_EQ(phone.ledger.apps_created, 1);
}

TEST(AndroidLifecycle, ALostContextIsRemadeWhileTheWindowStays) {
  Phone phone;
  phone.permission = true;
  phone.launch();
  phone.ledger.clear();
  phone.run(phone.machine.context_lost());
  EXPECT_EQ(phone.ledger.log,
            (std::vector<std::string>{"surface_lost", "drop_context", "make_context",
                                      "surface_created", "bind_camera_texture"}));
  EXPECT_TRUE(phone.machine.drawing());
}

TEST(AndroidLifecycle, TheWindowMayComeBeforeTheResumeOrGoAfterThePause) {
  Phone phone;
  phone.permission = true;
  phone.run(phone.machine.start());
  phone.run(phone.machine.window_created());  // made in the background: counts as paused
  EXPECT_TRUE(phone.ledger.app);
  EXPECT_FALSE(phone.machine.drawing());
  phone.resume();
  EXPECT_TRUE(phone.ledger.did("resume_app"));
  EXPECT_TRUE(phone.machine.drawing());
  EXPECT_TRUE(phone.ledger.session_running);
  phone.pause();
  EXPECT_FALSE(phone.machine.drawing());
  phone.run(phone.machine.window_destroyed());
  phone.run(phone.machine.destroy());
  EXPECT_FALSE(phone.ledger.app);
  EXPECT_FALSE(phone.ledger.session);
  EXPECT_FALSE(phone.ledger.context);
  EXPECT_EQ(phone.ledger.count("shutdown"), 1);
}

TEST(AndroidLifecycle, DestroyEndsAppThenSessionThenContext) {
  Phone phone;
  phone.permission = true;
  phone.launch();
  phone.ledger.clear();
  phone.pause();
  phone.run(phone.machine.destroy());
  EXPECT_EQ(phone.ledger.log, (std::vector<std::string>{"pause_app", "pause_session", "shutdown",
                                                        "destroy_session", "drop_context"}));
  phone.run(phone.machine.destroy());
  phone.run(phone.machine.resume());
  EXPECT_EQ(phone.ledger.count("shutdown"), 1);
}

TEST(AndroidLifecycle, InstallsArcoreThroughThePlayStoreAndConfirmsOnReturn) {
  Phone phone;
  phone.permission = true;
  phone.availability = {ArcoreCheck::Checking, ArcoreCheck::Checking, ArcoreCheck::NeedsInstall};
  phone.launch();
  EXPECT_EQ(phone.later, 2);
  EXPECT_EQ(phone.machine.ar_stage(), ArStage::Installing);
  EXPECT_TRUE(phone.ledger.did("request_install"));
  EXPECT_FALSE(phone.ledger.did("confirm_install"));
  phone.close_install_screen(true);
  EXPECT_EQ(phone.ledger.count("confirm_install"), 1);
  EXPECT_EQ(phone.machine.ar_stage(), ArStage::Ready);
  EXPECT_TRUE(phone.ledger.session_running);
  // Later resumes ask nothing again.
  phone.pause();
  phone.ledger.clear();
  phone.resume();
  EXPECT_EQ(phone.ledger.log, (std::vector<std::string>{"resume_app", "resume_session"}));
}

TEST(AndroidLifecycle, ADeclinedInstallIsToldOnceRememberedAndOfferedAgain) {
  Phone phone;
  phone.permission = true;
  phone.availability = {ArcoreCheck::NeedsInstall};
  phone.launch();
  phone.close_install_screen(false);
  EXPECT_EQ(phone.machine.ar_stage(), ArStage::Off);
  EXPECT_EQ(phone.machine.off_reason(), ArOffReason::InstallDeclined);
  ASSERT_EQ(phone.ledger.messages.size(), 1u);
  EXPECT_NE(phone.ledger.messages[0].find("not installed"), std::string::npos);
  EXPECT_TRUE(phone.machine.offer_ar());
  EXPECT_TRUE(phone.ledger.app);  // the app goes on without AR

  // Resumes do not ask again, in this process or the next.
  phone.pause();
  phone.resume();
  EXPECT_EQ(phone.ledger.count("request_install"), 1);
  Phone next(phone.machine.saved_state());
  next.permission = true;
  next.availability = {ArcoreCheck::NeedsInstall};
  next.launch();
  EXPECT_FALSE(next.ledger.did("request_install"));
  EXPECT_FALSE(next.ledger.did("check_permission"));
  EXPECT_TRUE(next.machine.offer_ar());

  // The person asks for AR: the install screen again, and this time it is installed.
  next.run(next.machine.ar_requested());
  EXPECT_TRUE(next.ledger.did("request_install"));
  next.close_install_screen(true);
  EXPECT_EQ(next.machine.ar_stage(), ArStage::Ready);
  EXPECT_FALSE(next.machine.offer_ar());
}

TEST(AndroidLifecycle, ARefusedCameraIsToldOnceAndAGrantInSettingsIsNoticed) {
  Phone phone;
  phone.launch();
  phone.answer_dialog(false);
  EXPECT_EQ(phone.machine.off_reason(), ArOffReason::PermissionDenied);
  ASSERT_EQ(phone.ledger.messages.size(), 1u);
  EXPECT_NE(phone.ledger.messages[0].find("camera"), std::string::npos);
  // Coming back without a change: checked quietly, not asked, not told again.
  phone.pause();
  phone.resume();
  EXPECT_EQ(phone.ledger.count("request_permission"), 1);
  EXPECT_EQ(phone.ledger.messages.size(), 1u);
  EXPECT_EQ(phone.machine.off_reason(), ArOffReason::PermissionDenied);
  // Allowed in the system settings meanwhile: AR starts at the next resume.
  phone.pause();
  phone.permission = true;
  phone.resume();
  EXPECT_EQ(phone.machine.ar_stage(), ArStage::Ready);
  EXPECT_TRUE(phone.ledger.session_running);
}

TEST(AndroidLifecycle, ARefusalSurvivesTheProcessAndTheButtonAsksAgain) {
  Phone phone;
  phone.launch();
  phone.answer_dialog(false);
  const std::vector<std::uint8_t> saved = phone.machine.saved_state();
  Phone next(saved);
  next.launch();
  EXPECT_FALSE(next.ledger.did("request_permission"));
  EXPECT_TRUE(next.ledger.messages.empty());
  EXPECT_TRUE(next.machine.offer_ar());
  next.run(next.machine.ar_requested());
  EXPECT_TRUE(next.ledger.did("request_permission"));
  next.answer_dialog(true);
  EXPECT_EQ(next.machine.ar_stage(), ArStage::Ready);

  // Saved states that are not ours start fresh.
  for (const std::vector<std::uint8_t>& junk :
       {std::vector<std::uint8_t>{}, std::vector<std::uint8_t>{1, 2, 3},
        std::vector<std::uint8_t>{'P', 'o', 's', 9, 1}, std::vector<std::uint8_t>(5000, 'P')}) {
    const AndroidLifecycle fresh(junk);
    EXPECT_EQ(fresh.ar_stage(), ArStage::Idle);
  }
}

TEST(AndroidLifecycle, UnsupportedPhonesAndFailuresLeaveTheAppRunning) {
  Phone unsupported;
  unsupported.permission = true;
  unsupported.availability = {ArcoreCheck::Unsupported};
  unsupported.launch();
  EXPECT_EQ(unsupported.machine.off_reason(), ArOffReason::Unsupported);
  EXPECT_FALSE(unsupported.machine.offer_ar());
  EXPECT_EQ(unsupported.ledger.messages.size(), 1u);
  EXPECT_TRUE(unsupported.machine.drawing());
  EXPECT_TRUE(unsupported.machine.saved_state().back() == 0);  // nothing to remember

  // Never knowing: given up after a while, tried again at the next resume.
  Phone offline;
  offline.permission = true;
  offline.availability = {ArcoreCheck::Checking};
  offline.launch();
  EXPECT_EQ(offline.machine.off_reason(), ArOffReason::Failed);
  EXPECT_EQ(offline.later, 49);
  offline.availability = {ArcoreCheck::Supported};
  offline.checks = 0;
  offline.pause();
  offline.resume();
  EXPECT_EQ(offline.machine.ar_stage(), ArStage::Ready);

  // The camera busy with another app: told, and the session resumed at the next resume.
  Phone busy;
  busy.permission = true;
  busy.camera_free = false;
  busy.launch();
  EXPECT_EQ(busy.machine.ar_stage(), ArStage::Ready);
  EXPECT_FALSE(busy.machine.session_running());
  EXPECT_EQ(busy.ledger.messages.size(), 1u);
  busy.camera_free = true;
  busy.pause();
  busy.resume();
  EXPECT_TRUE(busy.machine.session_running());

  // No GLES 3.0: said, and nothing else is tried on the window.
  Phone old;
  old.context_ok = false;
  old.launch();
  EXPECT_FALSE(old.ledger.app);
  EXPECT_FALSE(old.machine.drawing());
  EXPECT_EQ(old.ledger.messages.front(), "no OpenGL ES 3.0");

  // A renderer that cannot be made: the app is not tried again on the next window.
  Phone broken;
  broken.app_ok = false;
  broken.launch();
  broken.to_background();
  broken.to_foreground();
  EXPECT_EQ(broken.ledger.apps_created, 1);
  EXPECT_FALSE(broken.machine.drawing());
}

TEST(AndroidLifecycle, ASessionMadeBeforeTheWindowReachesTheAppWhenItExists) {
  Phone phone;
  phone.permission = true;
  phone.run(phone.machine.start());
  phone.resumed = true;
  phone.run(phone.machine.resume());
  EXPECT_TRUE(phone.ledger.session);
  EXPECT_FALSE(phone.ledger.source);
  phone.run(phone.machine.window_created());
  EXPECT_TRUE(phone.ledger.source);
  EXPECT_TRUE(phone.ledger.texture);
}
