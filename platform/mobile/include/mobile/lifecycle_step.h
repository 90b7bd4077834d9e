#pragma once
// What a phone shell is told to do next by its lifecycle state machine (android_lifecycle.h,
// ios_lifecycle.h). The machines know the order of things and nothing of the OS; the shells know
// the OS and carry the steps out in the order given. A step marked "answer" expects the shell to
// report how it went through the machine's matching call, whose steps come next.
//
// Thread-safe: plain data.

#include <string>
#include <vector>

namespace posable::mobile {

enum class Action {
  // The GL context.
  MakeContext,  // a GLES 3.0 context and its drawable on the window or layer, made current.
                // Answer: context_made
  DropContext,  // destroy it (the core has forgotten its objects already)
  // The app core's entry points (app/app.h).
  CreateApp,       // App::create, with the folders and no camera yet. Answer: app_ready
  SurfaceCreated,  // App::surface_created on the new context. Answer: app_ready
  SurfaceLost,     // App::surface_lost
  PauseApp,        // cancel the fingers down, then App::pause (saves the session, waits)
  ResumeApp,       // App::resume
  Shutdown,        // App::shutdown, then destroy the app and the camera it holds
  // Android only.
  SaveState,               // hand saved_state() to the glue (android_app::savedState)
  HideSystemBars,          // full screen again (immersive), as Android asks on each focus gain
  CheckPermission,         // is the camera permission granted? Answer: permission
  RequestPermission,       // Activity.requestPermissions(CAMERA). Answer: permission, when it comes
  CheckAvailability,       // ArCoreApk_checkAvailability. Answer: availability
  CheckAvailabilityLater,  // do CheckAvailability again in about 200 ms
  RequestInstall,          // ArCoreApk_requestInstall(user_requested = true). Answer: install
  ConfirmInstall,          // the same with user_requested = false, back from the install screen
  BindCameraTexture,       // a GL_TEXTURE_EXTERNAL_OES texture in the current context for the
                           // session (ArcoreSession::set_camera_texture)
  // The AR session (ARCore on Android, ARKit on iOS).
  CreateSession,   // create and configure it, paused. Answer: session_created
  AttachSource,    // hand the core its camera: App::set_source(ArcoreSource / ArkitSource)
  ResumeSession,   // ArSession_resume / -[ARSession runWithConfiguration:]. Answer: session_resumed
  PauseSession,    // ArSession_pause / -[ARSession pause]
  DestroySession,  // after the camera that reads it is gone
  // The person.
  ShowMessage,  // tell the person `message`: in the app's panel when the app exists, else the
                // OS's own way (a toast, an alert)
};

struct Step {
  Action action;
  std::string message;  // ShowMessage only
};

using Steps = std::vector<Step>;

/// The action's name, for logs and test messages ("make_context", ...).
const char* to_string(Action action);

}  // namespace posable::mobile
