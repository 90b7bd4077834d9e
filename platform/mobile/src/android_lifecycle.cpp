#include <mobile/android_lifecycle.h>

namespace posable::mobile {
namespace {

// ArCoreApk_checkAvailability may say "checking" for a while (a network query); it is asked
// again every 200 ms for up to 10 s.
constexpr int max_availability_tries = 50;

// saved_state(): a tag, a version, the reason AR is off (only the person's refusals are kept).
constexpr std::uint8_t state_tag[3] = {'P', 'o', 's'};
constexpr std::uint8_t state_version = 1;

const char* const permission_denied_message =
    "AR is off: Posable needs the camera to show the model in the room. Allow the camera for "
    "Posable in the system settings, or tap \"Use the camera\" to be asked again.";
const char* const unsupported_message =
    "This phone does not support ARCore: the model is shown over a still backdrop.";
const char* const unknown_message =
    "Could not find out whether this phone supports ARCore (is it offline?). AR is tried again "
    "when you come back to Posable.";

}  // namespace

AndroidLifecycle::AndroidLifecycle(std::span<const std::uint8_t> saved) {
  if (saved.size() != 5 || saved[0] != state_tag[0] || saved[1] != state_tag[1] ||
      saved[2] != state_tag[2] || saved[3] != state_version) {
    return;
  }
  const auto reason = static_cast<ArOffReason>(saved[4]);
  if (reason == ArOffReason::PermissionDenied || reason == ArOffReason::InstallDeclined) {
    stage_ = ArStage::Off;
    off_reason_ = reason;
  }
}

std::vector<std::uint8_t> AndroidLifecycle::saved_state() const {
  const bool refused = stage_ == ArStage::Off && (off_reason_ == ArOffReason::PermissionDenied ||
                                                  off_reason_ == ArOffReason::InstallDeclined);
  return {state_tag[0], state_tag[1], state_tag[2], state_version,
          static_cast<std::uint8_t>(refused ? off_reason_ : ArOffReason::None)};
}

Steps AndroidLifecycle::start() {
  started_ = true;
  return {};
}

Steps AndroidLifecycle::stop() {
  started_ = false;
  return {};
}

Steps AndroidLifecycle::resume() {
  Steps out;
  if (destroyed_) return out;
  resumed_ = true;
  core_.foreground(out);
  if (session_ && !session_running_) out.push_back({Action::ResumeSession, {}});
  switch (stage_) {
    case ArStage::Idle:
      check_permission(true, out);
      break;
    case ArStage::Installing:
      if (install_shown_) {
        install_shown_ = false;
        out.push_back({Action::ConfirmInstall, {}});
      }
      break;
    case ArStage::Off:
      // A permission granted in the settings meanwhile, or a failure that may have passed.
      if (off_reason_ == ArOffReason::PermissionDenied || off_reason_ == ArOffReason::Failed) {
        check_permission(false, out);
      }
      break;
    case ArStage::CheckingPermission:
    case ArStage::AskingPermission:
    case ArStage::CheckingAvailability:
    case ArStage::CreatingSession:
    case ArStage::Ready:
      break;
  }
  return out;
}

Steps AndroidLifecycle::pause() {
  Steps out;
  if (destroyed_) return out;
  resumed_ = false;
  core_.background(out);
  if (session_running_) {
    out.push_back({Action::PauseSession, {}});
    session_running_ = false;
  }
  return out;
}

Steps AndroidLifecycle::window_created() {
  Steps out;
  if (destroyed_) return out;
  window_ = true;
  if (!core_.has_context()) out.push_back({Action::MakeContext, {}});
  return out;
}

Steps AndroidLifecycle::window_destroyed() {
  Steps out;
  window_ = false;
  const bool had_context = core_.has_context();
  core_.context_gone(out);
  if (had_context) out.push_back({Action::DropContext, {}});
  texture_bound_ = false;
  return out;
}

Steps AndroidLifecycle::context_lost() {
  Steps out;
  if (!core_.has_context()) return out;
  core_.context_gone(out);
  out.push_back({Action::DropContext, {}});
  texture_bound_ = false;
  if (window_ && !destroyed_) out.push_back({Action::MakeContext, {}});
  return out;
}

Steps AndroidLifecycle::focus_changed(bool focused) {
  focused_ = focused;
  Steps out;
  if (focused && !destroyed_) out.push_back({Action::HideSystemBars, {}});
  return out;
}

Steps AndroidLifecycle::save_state() { return {{Action::SaveState, {}}}; }

Steps AndroidLifecycle::destroy() {
  Steps out;
  if (destroyed_) return out;
  destroyed_ = true;
  resumed_ = false;
  if (session_running_) {
    out.push_back({Action::PauseSession, {}});
    session_running_ = false;
  }
  // The app goes first, with its context still current, and the camera reading the session
  // with it; then the session; then the context.
  const bool had_context = core_.has_context();
  core_.end(out);
  source_attached_ = false;
  if (session_) {
    out.push_back({Action::DestroySession, {}});
    session_ = false;
  }
  core_.context_gone(out);
  if (had_context) out.push_back({Action::DropContext, {}});
  return out;
}

Steps AndroidLifecycle::context_made(bool ok, const std::string& message) {
  Steps out;
  core_.context_made(ok, message, out);
  return out;
}

Steps AndroidLifecycle::app_ready(bool ok, const std::string& message) {
  Steps out;
  core_.app_ready(ok, message, out);
  if (ok) hand_camera(out);
  return out;
}

void AndroidLifecycle::check_permission(bool may_ask, Steps& out) {
  stage_ = ArStage::CheckingPermission;
  off_reason_ = ArOffReason::None;
  may_ask_permission_ = may_ask;
  out.push_back({Action::CheckPermission, {}});
}

Steps AndroidLifecycle::permission(bool granted) {
  Steps out;
  if (stage_ == ArStage::CheckingPermission) {
    if (granted) {
      check_availability(out);
    } else if (may_ask_permission_) {
      stage_ = ArStage::AskingPermission;
      out.push_back({Action::RequestPermission, {}});
    } else {
      turn_off(ArOffReason::PermissionDenied, {}, out);  // told before: not again
    }
  } else if (stage_ == ArStage::AskingPermission) {
    if (granted) {
      check_availability(out);
    } else {
      turn_off(ArOffReason::PermissionDenied, permission_denied_message, out);
    }
  }
  return out;
}

void AndroidLifecycle::check_availability(Steps& out) {
  stage_ = ArStage::CheckingAvailability;
  availability_tries_ = 1;
  out.push_back({Action::CheckAvailability, {}});
}

Steps AndroidLifecycle::availability(ArcoreCheck check) {
  Steps out;
  if (stage_ != ArStage::CheckingAvailability) return out;
  switch (check) {
    case ArcoreCheck::Supported:
      create_session(out);
      break;
    case ArcoreCheck::NeedsInstall:
      stage_ = ArStage::Installing;
      install_shown_ = false;
      out.push_back({Action::RequestInstall, {}});
      break;
    case ArcoreCheck::Checking:
      if (availability_tries_ < max_availability_tries) {
        ++availability_tries_;
        out.push_back({Action::CheckAvailabilityLater, {}});
      } else {
        turn_off(ArOffReason::Failed, unknown_message, out);
      }
      break;
    case ArcoreCheck::Unsupported:
      turn_off(ArOffReason::Unsupported, unsupported_message, out);
      break;
    case ArcoreCheck::Unknown:
      turn_off(ArOffReason::Failed, unknown_message, out);
      break;
  }
  return out;
}

Steps AndroidLifecycle::install(InstallOutcome outcome, const std::string& message) {
  Steps out;
  if (stage_ != ArStage::Installing) return out;
  switch (outcome) {
    case InstallOutcome::Installed:
      create_session(out);
      break;
    case InstallOutcome::Requested:
      install_shown_ = true;  // the activity pauses for the install screen; confirm on resume
      break;
    case InstallOutcome::Failed:
      turn_off(ArOffReason::InstallDeclined,
               "AR is off: " + message + ". Tap \"Use the camera\" to install it.", out);
      break;
  }
  return out;
}

void AndroidLifecycle::create_session(Steps& out) {
  stage_ = ArStage::CreatingSession;
  out.push_back({Action::CreateSession, {}});
}

Steps AndroidLifecycle::session_created(bool ok, const std::string& message) {
  Steps out;
  if (stage_ != ArStage::CreatingSession) return out;
  if (!ok) {
    turn_off(ArOffReason::Failed, "AR is off: " + message, out);
    return out;
  }
  stage_ = ArStage::Ready;
  session_ = true;
  hand_camera(out);
  if (resumed_) out.push_back({Action::ResumeSession, {}});
  return out;
}

Steps AndroidLifecycle::session_resumed(bool ok, const std::string& message) {
  Steps out;
  session_running_ = ok && session_;
  if (!ok) out.push_back({Action::ShowMessage, message});
  return out;
}

Steps AndroidLifecycle::ar_requested() {
  Steps out;
  if (!offer_ar()) return out;
  stage_ = ArStage::Idle;
  off_reason_ = ArOffReason::None;
  if (resumed_) check_permission(true, out);
  return out;
}

void AndroidLifecycle::turn_off(ArOffReason reason, const std::string& message, Steps& out) {
  stage_ = ArStage::Off;
  off_reason_ = reason;
  if (!message.empty()) out.push_back({Action::ShowMessage, message});
}

void AndroidLifecycle::hand_camera(Steps& out) {
  if (!session_ || !core_.app_live()) return;
  if (!source_attached_) {
    out.push_back({Action::AttachSource, {}});
    source_attached_ = true;
  }
  if (core_.can_draw() && !texture_bound_) {
    out.push_back({Action::BindCameraTexture, {}});
    texture_bound_ = true;
  }
}

bool AndroidLifecycle::drawing() const { return core_.can_draw() && window_ && resumed_; }

bool AndroidLifecycle::offer_ar() const {
  return stage_ == ArStage::Off && off_reason_ != ArOffReason::Unsupported;
}

}  // namespace posable::mobile
