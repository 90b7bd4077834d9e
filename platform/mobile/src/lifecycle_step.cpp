#include <mobile/lifecycle_step.h>

namespace posable::mobile {

const char* to_string(Action action) {
  switch (action) {
    case Action::MakeContext:
      return "make_context";
    case Action::DropContext:
      return "drop_context";
    case Action::CreateApp:
      return "create_app";
    case Action::SurfaceCreated:
      return "surface_created";
    case Action::SurfaceLost:
      return "surface_lost";
    case Action::PauseApp:
      return "pause_app";
    case Action::ResumeApp:
      return "resume_app";
    case Action::Shutdown:
      return "shutdown";
    case Action::SaveState:
      return "save_state";
    case Action::HideSystemBars:
      return "hide_system_bars";
    case Action::CheckPermission:
      return "check_permission";
    case Action::RequestPermission:
      return "request_permission";
    case Action::CheckAvailability:
      return "check_availability";
    case Action::CheckAvailabilityLater:
      return "check_availability_later";
    case Action::RequestInstall:
      return "request_install";
    case Action::ConfirmInstall:
      return "confirm_install";
    case Action::BindCameraTexture:
      return "bind_camera_texture";
    case Action::CreateSession:
      return "create_session";
    case Action::AttachSource:
      return "attach_source";
    case Action::ResumeSession:
      return "resume_session";
    case Action::PauseSession:
      return "pause_session";
    case Action::DestroySession:
      return "destroy_session";
    case Action::ShowMessage:
      return "show_message";
  }
  return "?";
}

}  // namespace posable::mobile
