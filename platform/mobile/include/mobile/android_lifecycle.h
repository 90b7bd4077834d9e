#pragma once
// The Android app's lifecycle as a state machine: the native glue's commands (APP_CMD_START,
// RESUME, PAUSE, STOP, INIT_WINDOW, TERM_WINDOW, GAINED/LOST_FOCUS, SAVE_STATE, DESTROY), a lost
// EGL context, and the answers of the camera permission and ARCore's availability check and
// install round trip come in; the steps to take (lifecycle_step.h) come out.
//
// The order it keeps:
// - The GL context lives with the window: INIT_WINDOW makes it (then App::create the first time,
//   App::surface_created after), TERM_WINDOW drops it (App::surface_lost first). A lost context
//   is remade the same way while the window stays.
// - App::pause / resume follow APP_CMD_PAUSE / RESUME, and the ARCore session pauses and resumes
//   with them, as ARCore asks of Activity.onPause / onResume.
// - AR is optional: the app runs at once over a still camera; on the first resume it checks the
//   camera permission (asking for it), then whether ARCore is installed (offering the install
//   screen, and asking again with user_requested = false when the activity comes back from it),
//   then creates the session and hands the core its camera. A refusal is told once and
//   remembered across process restarts (saved_state); offer_ar() says when the panel should
//   offer to try again (ar_requested). A permission granted later in the system settings is
//   noticed at the next resume.
//
// Thread: not thread-safe; the glue's thread, which is the GL thread.

#include <mobile/core_lifecycle.h>
#include <mobile/lifecycle_step.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace posable::mobile {

/// ArCoreApk_checkAvailability's answer as ar::ArcoreAvailability gives it.
enum class ArcoreCheck { Supported, NeedsInstall, Checking, Unsupported, Unknown };

/// ArCoreApk_requestInstall's answer (ar::request_arcore_install): Failed carries why.
enum class InstallOutcome { Installed, Requested, Failed };

/// Where AR stands.
enum class ArStage {
  Idle,  // not started (before the first resume)
  CheckingPermission,
  AskingPermission,  // the system's permission dialog is up
  CheckingAvailability,
  Installing,  // ARCore's install screen is up, or was asked for
  CreatingSession,
  Ready,  // the session exists; the core has the camera once the app does
  Off,    // no AR (off_reason says why); the app runs over a still camera
};

enum class ArOffReason { None, PermissionDenied, InstallDeclined, Unsupported, Failed };

class AndroidLifecycle {
 public:
  /// `saved`: android_app::savedState from a previous process, as saved_state() made it (empty
  /// or unreadable: a fresh start).
  explicit AndroidLifecycle(std::span<const std::uint8_t> saved = {});

  // The glue's commands.
  Steps start();
  Steps resume();
  Steps pause();
  Steps stop();
  Steps window_created();
  Steps window_destroyed();
  Steps focus_changed(bool focused);
  Steps save_state();
  Steps destroy();
  /// EGL reported EGL_CONTEXT_LOST (eglSwapBuffers or eglMakeCurrent).
  Steps context_lost();

  // Answers.
  Steps context_made(bool ok, const std::string& message = {});
  Steps app_ready(bool ok, const std::string& message = {});
  Steps permission(bool granted);
  Steps availability(ArcoreCheck check);
  Steps install(InstallOutcome outcome, const std::string& message = {});
  Steps session_created(bool ok, const std::string& message = {});
  Steps session_resumed(bool ok, const std::string& message = {});

  /// The person asked for AR again (the panel's button, shown while offer_ar()).
  Steps ar_requested();

  /// Draw frames now: the app has a renderer on the window and the activity is resumed.
  [[nodiscard]] bool drawing() const;
  [[nodiscard]] bool offer_ar() const;
  [[nodiscard]] ArStage ar_stage() const { return stage_; }
  [[nodiscard]] ArOffReason off_reason() const { return off_reason_; }
  [[nodiscard]] bool session_running() const { return session_running_; }
  [[nodiscard]] bool focused() const { return focused_; }
  /// What a later process should know (android_app::savedState): the person's refusals.
  [[nodiscard]] std::vector<std::uint8_t> saved_state() const;

 private:
  void check_permission(bool may_ask, Steps& out);
  void check_availability(Steps& out);
  void create_session(Steps& out);
  void turn_off(ArOffReason reason, const std::string& message, Steps& out);
  void hand_camera(Steps& out);

  CoreLifecycle core_;
  bool started_ = false;
  bool resumed_ = false;
  bool focused_ = false;
  bool window_ = false;
  bool destroyed_ = false;

  ArStage stage_ = ArStage::Idle;
  ArOffReason off_reason_ = ArOffReason::None;
  bool may_ask_permission_ = true;  // this check may show the dialog
  bool install_shown_ = false;      // back from the install screen: confirm on the next resume
  int availability_tries_ = 0;
  bool session_ = false;
  bool session_running_ = false;
  bool source_attached_ = false;
  bool texture_bound_ = false;  // for the current context
};

}  // namespace posable::mobile
