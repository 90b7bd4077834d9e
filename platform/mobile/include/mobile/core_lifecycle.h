#pragma once
// When a phone calls the app core's entry points (app/app.h), whatever the OS calls its events:
// create once a GL context is current, surface_lost / surface_created when contexts go and come,
// pause / resume paired with the foreground, shutdown once. The Android and iOS machines
// (android_lifecycle.h, ios_lifecycle.h) drive one of these from their own events.
//
// Thread: not thread-safe; the GL thread.

#include <mobile/lifecycle_step.h>

#include <string>

namespace posable::mobile {

class CoreLifecycle {
 public:
  /// The answer to MakeContext. A failure is told to the person; a current context creates the
  /// app the first time, else gives it the new context.
  void context_made(bool ok, const std::string& message, Steps& out);
  /// The answer to CreateApp or SurfaceCreated; a failure is told to the person. An app that
  /// cannot be created is not tried again.
  void app_ready(bool ok, const std::string& message, Steps& out);
  /// The context is going: the app forgets its GL objects first.
  void context_gone(Steps& out);
  /// The app comes to the foreground or leaves it; pause and resume stay paired, and an app
  /// created in the background counts as paused.
  void foreground(Steps& out);
  void background(Steps& out);
  /// The app ends: shutdown once, if it was ever made.
  void end(Steps& out);

  [[nodiscard]] bool app_live() const { return app_ == AppState::Live; }
  [[nodiscard]] bool has_context() const { return context_; }
  /// The app exists, has a renderer on the current context and may draw.
  [[nodiscard]] bool can_draw() const { return app_live() && context_ && renderer_; }
  [[nodiscard]] bool in_foreground() const { return foreground_; }

 private:
  enum class AppState { None, Creating, Live, Failed, Ended };
  AppState app_ = AppState::None;
  bool context_ = false;
  bool renderer_ = false;  // the app has a renderer on the current context
  bool foreground_ = false;
  bool app_paused_ = false;
};

}  // namespace posable::mobile
