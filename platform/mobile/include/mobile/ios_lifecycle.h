#pragma once
// The iOS app's lifecycle as a state machine: the view controller's viewDidLoad, viewDidAppear,
// viewWillDisappear, the application's didBecomeActive, willResignActive, didEnterBackground,
// willEnterForeground and willTerminate, and the answers about the GL context, the app and the
// ARKit session come in; the steps to take (lifecycle_step.h) come out.
//
// The order it keeps:
// - viewDidLoad makes the EAGL context, then the app (App::create). The context lives as long as
//   the view: iOS does not take it away in the background, so surface_lost is never needed; but
//   no GL call may run in the background, so drawing() is false from didEnterBackground to
//   willEnterForeground (the shell stops the display link and calls glFinish).
// - App::pause on willResignActive (it saves the session and waits: the app may be killed from
//   the background without another word), App::resume on didBecomeActive.
// - ARKit runs while the view is on screen and the app in the foreground, and pauses otherwise.
//   Without world tracking (ARWorldTrackingConfiguration.isSupported) the app runs over a still
//   camera. ARKit asks for the camera itself on the first run; a refusal arrives as a session
//   failure (session_failed), is told to the person, and the run is tried again at the next
//   activation (iOS restarts the app when the permission changes in Settings anyway).
//
// Thread: not thread-safe; the main thread, which is the GL thread on iOS.

#include <mobile/core_lifecycle.h>
#include <mobile/lifecycle_step.h>

#include <string>

namespace posable::mobile {

class IosLifecycle {
 public:
  /// `world_tracking`: ARWorldTrackingConfiguration.isSupported.
  explicit IosLifecycle(bool world_tracking) : world_tracking_(world_tracking) {}

  // UIKit's calls.
  Steps view_loaded();
  Steps view_appeared();
  Steps view_disappearing();
  Steps became_active();
  Steps resigning_active();
  Steps entered_background();
  Steps entering_foreground();
  Steps terminating();

  // Answers.
  Steps context_made(bool ok, const std::string& message = {});
  Steps app_ready(bool ok, const std::string& message = {});
  Steps session_created(bool ok, const std::string& message = {});
  /// -[ARSessionObserver session:didFailWithError:]: the session stopped; `message` says why.
  Steps session_failed(const std::string& message);

  /// Draw on the display link now: the view is on screen, the app not in the background.
  [[nodiscard]] bool drawing() const;
  [[nodiscard]] bool session_running() const { return session_running_; }
  [[nodiscard]] bool has_session() const { return session_; }

 private:
  void run_or_pause(Steps& out);

  CoreLifecycle core_;
  bool world_tracking_ = false;
  bool visible_ = false;
  bool active_ = false;
  bool background_ = false;
  bool terminated_ = false;
  bool session_ = false;
  bool session_running_ = false;
  bool session_failed_ = false;  // ARKit stopped it: run again only at the next activation
};

}  // namespace posable::mobile
