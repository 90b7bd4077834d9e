#pragma once
// The phones' own rows at the end of the app's panel (app::Host::extra_panel): open a model with
// the system's document picker, share the newest export, and turn AR on again after a refusal.
//
// Thread: the GL thread, inside App::frame (Dear ImGui is building the panel).

#include <functional>

namespace posable::mobile {

struct PhonePanel {
  std::function<void()> pick_model;         // show the system's document picker
  std::function<void()> share_last_export;  // the share sheet for newest_export (exports.h)
  std::function<bool()> offer_ar;           // show "Use the camera"
  std::function<void()> use_camera;         // the person asked for AR again
};

/// The panel rows as an app::Host::extra_panel; rows whose function is empty are left out.
std::function<void()> phone_panel(PhonePanel panel);

}  // namespace posable::mobile
