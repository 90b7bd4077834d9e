#include <mobile/core_lifecycle.h>

namespace posable::mobile {

void CoreLifecycle::context_made(bool ok, const std::string& message, Steps& out) {
  if (!ok) {
    out.push_back({Action::ShowMessage, message});
    return;
  }
  context_ = true;
  if (app_ == AppState::None) {
    app_ = AppState::Creating;
    out.push_back({Action::CreateApp, {}});
  } else if (app_ == AppState::Live) {
    out.push_back({Action::SurfaceCreated, {}});
  }
}

void CoreLifecycle::app_ready(bool ok, const std::string& message, Steps& out) {
  if (app_ == AppState::Creating) {
    app_ = ok ? AppState::Live : AppState::Failed;
    app_paused_ = !foreground_;
  }
  renderer_ = ok && app_ == AppState::Live;
  if (!ok) out.push_back({Action::ShowMessage, message});
}

void CoreLifecycle::context_gone(Steps& out) {
  if (!context_) return;
  if (app_ == AppState::Live) out.push_back({Action::SurfaceLost, {}});
  renderer_ = false;
  context_ = false;
}

void CoreLifecycle::foreground(Steps& out) {
  foreground_ = true;
  if (app_ == AppState::Live && app_paused_) {
    out.push_back({Action::ResumeApp, {}});
    app_paused_ = false;
  }
}

void CoreLifecycle::background(Steps& out) {
  foreground_ = false;
  if (app_ == AppState::Live && !app_paused_) {
    out.push_back({Action::PauseApp, {}});
    app_paused_ = true;
  }
}

void CoreLifecycle::end(Steps& out) {
  if (app_ == AppState::Live) out.push_back({Action::Shutdown, {}});
  app_ = AppState::Ended;
  renderer_ = false;
}

}  // namespace posable::mobile
