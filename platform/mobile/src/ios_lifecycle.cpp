#include <mobile/ios_lifecycle.h>

namespace posable::mobile {
namespace {

const char* const no_world_tracking_message =
    "This device does not support ARKit world tracking: the model is shown over a still "
    "backdrop.";

}  // namespace

Steps IosLifecycle::view_loaded() {
  Steps out;
  if (terminated_ || core_.has_context()) return out;
  out.push_back({Action::MakeContext, {}});
  return out;
}

Steps IosLifecycle::context_made(bool ok, const std::string& message) {
  Steps out;
  core_.context_made(ok, message, out);
  return out;
}

Steps IosLifecycle::app_ready(bool ok, const std::string& message) {
  Steps out;
  core_.app_ready(ok, message, out);
  if (!ok || session_) return out;
  if (world_tracking_) {
    out.push_back({Action::CreateSession, {}});
  } else {
    out.push_back({Action::ShowMessage, no_world_tracking_message});
  }
  return out;
}

Steps IosLifecycle::session_created(bool ok, const std::string& message) {
  Steps out;
  if (!ok) {
    out.push_back({Action::ShowMessage, "AR is off: " + message});
    return out;
  }
  session_ = true;
  if (core_.app_live()) out.push_back({Action::AttachSource, {}});
  run_or_pause(out);
  return out;
}

Steps IosLifecycle::session_failed(const std::string& message) {
  Steps out;
  session_running_ = false;
  session_failed_ = true;
  out.push_back({Action::ShowMessage, message});
  return out;
}

Steps IosLifecycle::view_appeared() {
  Steps out;
  visible_ = true;
  run_or_pause(out);
  return out;
}

Steps IosLifecycle::view_disappearing() {
  Steps out;
  visible_ = false;
  run_or_pause(out);
  return out;
}

Steps IosLifecycle::became_active() {
  Steps out;
  if (terminated_) return out;
  active_ = true;
  background_ = false;
  session_failed_ = false;
  core_.foreground(out);
  run_or_pause(out);
  return out;
}

Steps IosLifecycle::resigning_active() {
  Steps out;
  active_ = false;
  core_.background(out);
  return out;
}

Steps IosLifecycle::entered_background() {
  Steps out;
  active_ = false;
  background_ = true;
  core_.background(out);
  run_or_pause(out);
  return out;
}

Steps IosLifecycle::entering_foreground() {
  background_ = false;
  return {};
}

Steps IosLifecycle::terminating() {
  Steps out;
  if (terminated_) return out;
  terminated_ = true;
  if (session_running_) {
    out.push_back({Action::PauseSession, {}});
    session_running_ = false;
  }
  const bool had_context = core_.has_context();
  core_.end(out);
  if (session_) {
    out.push_back({Action::DestroySession, {}});
    session_ = false;
  }
  core_.context_gone(out);
  if (had_context) out.push_back({Action::DropContext, {}});
  return out;
}

void IosLifecycle::run_or_pause(Steps& out) {
  // ARKit runs while it can be seen: on screen and in the foreground. A run while merely
  // inactive (a call banner, the control centre) goes on; a new one waits for the activation.
  const bool wanted = session_ && visible_ && !background_ && !session_failed_;
  if (wanted && !session_running_ && active_) {
    out.push_back({Action::ResumeSession, {}});
    session_running_ = true;
  } else if (!wanted && session_running_) {
    out.push_back({Action::PauseSession, {}});
    session_running_ = false;
  }
}

bool IosLifecycle::drawing() const { return core_.can_draw() && visible_ && !background_; }

}  // namespace posable::mobile
