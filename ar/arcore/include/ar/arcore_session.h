#pragma once
// The ARCore session's life, through the ARCore C API: is ARCore available and installed
// (ArCoreApk_*), create and configure the session (horizontal plane finding, ambient light
// estimation, latest-camera-image updates, auto focus), pause and resume it with the activity,
// and tell it the view's geometry and the camera texture. The Android shell drives this from its
// lifecycle callbacks; ArcoreSource reads frames from the session it holds.
//
// Threading: availability and install run on the thread that has the JNIEnv (the activity's);
// create, resume, pause and destroy on that thread too, as ARCore's reference asks of
// Activity.onResume/onPause; set_camera_texture and set_display_geometry on the GL thread, before
// the frame's ArcoreSource::update.

#include <ar/result.h>

#include <cstdint>
#include <memory>

struct ArSession_;

namespace posable::ar {

enum class ArcoreAvailability {
  Supported,     // installed and up to date: create a session
  NeedsInstall,  // the device is supported but ARCore is missing or too old: request_install
  Checking,      // ARCore is still finding out (a network query): ask again in about 200 ms
  Unsupported,   // this device cannot run ARCore
  Unknown,       // the check failed or timed out (offline?): ask again later, or run without AR
};

/// "supported", "needs_install", "checking", "unsupported", "unknown".
const char* to_string(ArcoreAvailability availability);

/// ArCoreApk_checkAvailability. `env` is the JNIEnv*, `context` a jobject Context.
ArcoreAvailability arcore_availability(void* env, void* context);

enum class ArcoreInstall {
  Installed,  // ready: create the session
  Requested,  // ARCore's install screen is showing; the activity pauses. On its next resume call
              // request_arcore_install again with user_requested = false.
};

/// ArCoreApk_requestInstall. `user_requested` is true when the person asked for AR just now (the
/// first call), false when the app comes back from the install screen. Fails with a message to
/// show when the person declined or the device cannot run ARCore.
Result<ArcoreInstall> request_arcore_install(void* env, void* activity, bool user_requested);

struct ArcoreConfig {
  bool plane_finding = true;     // horizontal planes, for placing the model
  bool light_estimation = true;  // ambient intensity and colour correction
};

class ArcoreSession {
 public:
  /// Creates and configures a session; it starts paused (call resume()). Ask for the camera
  /// permission first: without it this fails with a message saying so.
  static Result<std::unique_ptr<ArcoreSession>> create(void* env, void* context,
                                                       const ArcoreConfig& config = {});
  ~ArcoreSession();
  ArcoreSession(const ArcoreSession&) = delete;
  ArcoreSession& operator=(const ArcoreSession&) = delete;

  /// ArSession_resume, from Activity.onResume.
  Status resume();
  /// ArSession_pause, from Activity.onPause. Frames stop; update() then reports Waiting.
  Status pause();
  [[nodiscard]] bool running() const { return running_; }

  /// The view's size in pixels and the display's rotation (android.view.Surface ROTATION_0..270
  /// as 0..3), whenever the surface changes.
  void set_display_geometry(int surface_rotation, int width, int height);

  /// The GL_TEXTURE_EXTERNAL_OES texture ARCore fills with the camera image on each update. ARCore
  /// needs one even when only the CPU image is used.
  void set_camera_texture(std::uint32_t texture_name);

  [[nodiscard]] ArSession_* handle() const { return session_; }

 private:
  explicit ArcoreSession(ArSession_* session) : session_(session) {}
  ArSession_* session_ = nullptr;
  bool running_ = false;
};

}  // namespace posable::ar
