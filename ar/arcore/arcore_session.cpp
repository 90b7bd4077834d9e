#include <ar/arcore_session.h>
#include <arcore_c_api.h>

#include <string>

namespace posable::ar {
namespace {

std::string status_message(ArStatus status) {
  switch (status) {
    case AR_ERROR_CAMERA_PERMISSION_NOT_GRANTED:
      return "the app has no camera permission; allow the camera in the app's settings";
    case AR_ERROR_CAMERA_NOT_AVAILABLE:
      return "the camera is in use by another app";
    case AR_UNAVAILABLE_ARCORE_NOT_INSTALLED:
      return "Google Play Services for AR is not installed";
    case AR_UNAVAILABLE_DEVICE_NOT_COMPATIBLE:
      return "this device does not support ARCore";
    case AR_UNAVAILABLE_APK_TOO_OLD:
      return "Google Play Services for AR is too old; update it from the Play Store";
    case AR_UNAVAILABLE_SDK_TOO_OLD:
      return "this app is too old for the installed ARCore; update the app";
    case AR_UNAVAILABLE_USER_DECLINED_INSTALLATION:
      return "Google Play Services for AR was not installed";
    case AR_ERROR_UNSUPPORTED_CONFIGURATION:
      return "this device does not support the AR configuration (planes, light estimation)";
    case AR_ERROR_ILLEGAL_STATE:
      return "ARCore is in the wrong state for this call";
    default:
      return "ARCore error " + std::to_string(static_cast<int>(status));
  }
}

}  // namespace

const char* to_string(ArcoreAvailability availability) {
  switch (availability) {
    case ArcoreAvailability::Supported:
      return "supported";
    case ArcoreAvailability::NeedsInstall:
      return "needs_install";
    case ArcoreAvailability::Checking:
      return "checking";
    case ArcoreAvailability::Unsupported:
      return "unsupported";
    case ArcoreAvailability::Unknown:
      return "unknown";
  }
  return "unknown";
}

ArcoreAvailability arcore_availability(void* env, void* context) {
  ArAvailability availability = AR_AVAILABILITY_UNKNOWN_ERROR;
  ArCoreApk_checkAvailability(env, context, &availability);
  switch (availability) {
    case AR_AVAILABILITY_SUPPORTED_INSTALLED:
      return ArcoreAvailability::Supported;
    case AR_AVAILABILITY_SUPPORTED_NOT_INSTALLED:
    case AR_AVAILABILITY_SUPPORTED_APK_TOO_OLD:
      return ArcoreAvailability::NeedsInstall;
    case AR_AVAILABILITY_UNKNOWN_CHECKING:
      return ArcoreAvailability::Checking;
    case AR_AVAILABILITY_UNSUPPORTED_DEVICE_NOT_CAPABLE:
      return ArcoreAvailability::Unsupported;
    default:
      return ArcoreAvailability::Unknown;
  }
}

Result<ArcoreInstall> request_arcore_install(void* env, void* activity, bool user_requested) {
  ArInstallStatus install = AR_INSTALL_STATUS_INSTALLED;
  const ArStatus status = ArCoreApk_requestInstall(env, activity, user_requested ? 1 : 0, &install);
  if (status != AR_SUCCESS) {
    return Result<ArcoreInstall>::failure("ARCore install: " + status_message(status));
  }
  return install == AR_INSTALL_STATUS_INSTALL_REQUESTED ? ArcoreInstall::Requested
                                                        : ArcoreInstall::Installed;
}

Result<std::unique_ptr<ArcoreSession>> ArcoreSession::create(void* env, void* context,
                                                             const ArcoreConfig& config) {
  using R = Result<std::unique_ptr<ArcoreSession>>;
  ArSession* session = nullptr;
  if (const ArStatus status = ArSession_create(env, context, &session); status != AR_SUCCESS) {
    return R::failure("ARCore session: " + status_message(status));
  }
  std::unique_ptr<ArcoreSession> out(new ArcoreSession(session));

  ArConfig* ar_config = nullptr;
  ArConfig_create(session, &ar_config);
  ArConfig_setPlaneFindingMode(
      session, ar_config,
      config.plane_finding ? AR_PLANE_FINDING_MODE_HORIZONTAL : AR_PLANE_FINDING_MODE_DISABLED);
  ArConfig_setLightEstimationMode(session, ar_config,
                                  config.light_estimation
                                      ? AR_LIGHT_ESTIMATION_MODE_AMBIENT_INTENSITY
                                      : AR_LIGHT_ESTIMATION_MODE_DISABLED);
  // The frame loop must not wait for the camera: update() returns the latest image at once.
  ArConfig_setUpdateMode(session, ar_config, AR_UPDATE_MODE_LATEST_CAMERA_IMAGE);
  ArConfig_setFocusMode(session, ar_config, AR_FOCUS_MODE_AUTO);
  const ArStatus status = ArSession_configure(session, ar_config);
  ArConfig_destroy(ar_config);
  if (status != AR_SUCCESS) return R::failure("ARCore configuration: " + status_message(status));
  return out;
}

ArcoreSession::~ArcoreSession() {
  if (session_ != nullptr) ArSession_destroy(session_);
}

Status ArcoreSession::resume() {
  if (const ArStatus status = ArSession_resume(session_); status != AR_SUCCESS) {
    return Status::failure("ARCore resume: " + status_message(status));
  }
  running_ = true;
  return {};
}

Status ArcoreSession::pause() {
  running_ = false;
  if (const ArStatus status = ArSession_pause(session_); status != AR_SUCCESS) {
    return Status::failure("ARCore pause: " + status_message(status));
  }
  return {};
}

void ArcoreSession::set_display_geometry(int surface_rotation, int width, int height) {
  ArSession_setDisplayGeometry(session_, surface_rotation, width, height);
}

void ArcoreSession::set_camera_texture(std::uint32_t texture_name) {
  ArSession_setCameraTextureName(session_, texture_name);
}

}  // namespace posable::ar
