#pragma once
// A stand-in for the ARCore C API header, written for Posable's tests from Google's public
// reference (developers.google.com/ar/reference/c). It declares exactly the types, constants and
// functions that ar/arcore/ uses, with the names, parameter types and enum values the reference
// gives, so that the bridge compiles unchanged against this header on the desktop and against the
// SDK's own header on Android. tests/sdk/arcore/fake_arcore.cpp implements them over a recorded
// session; see fake_arcore.h for what the fake models and what it leaves out.

#include <stdint.h>  // NOLINT(modernize-deprecated-headers): a C header

#ifdef __cplusplus
extern "C" {
#endif

// Handles. The API hands out pointers to opaque structs; who owns which is as in the reference:
// sessions, configs, frames, poses, intrinsics, light estimates and lists are created and
// destroyed by the app; cameras, images and trackables are acquired and released.
typedef struct ArSession_ ArSession;
typedef struct ArConfig_ ArConfig;
typedef struct ArFrame_ ArFrame;
typedef struct ArCamera_ ArCamera;
typedef struct ArCameraIntrinsics_ ArCameraIntrinsics;
typedef struct ArPose_ ArPose;
typedef struct ArImage_ ArImage;
typedef struct ArLightEstimate_ ArLightEstimate;
typedef struct ArTrackable_ ArTrackable;
typedef struct ArTrackableList_ ArTrackableList;
typedef struct ArPlane_ ArPlane;
typedef struct ArHitResult_ ArHitResult;
typedef struct ArHitResultList_ ArHitResultList;

// Enumerations are 32-bit, as the reference fixes them for ABI stability.
#ifdef __cplusplus
#define POSABLE_FAKE_AR_ENUM(name) enum name : int32_t
#else
#define POSABLE_FAKE_AR_ENUM(name) \
  typedef int32_t name;            \
  enum
#endif

POSABLE_FAKE_AR_ENUM(ArStatus){
    AR_SUCCESS = 0,
    AR_ERROR_INVALID_ARGUMENT = -1,
    AR_ERROR_FATAL = -2,
    AR_ERROR_SESSION_PAUSED = -3,
    AR_ERROR_SESSION_NOT_PAUSED = -4,
    AR_ERROR_NOT_TRACKING = -5,
    AR_ERROR_TEXTURE_NOT_SET = -6,
    AR_ERROR_MISSING_GL_CONTEXT = -7,
    AR_ERROR_UNSUPPORTED_CONFIGURATION = -8,
    AR_ERROR_CAMERA_PERMISSION_NOT_GRANTED = -9,
    AR_ERROR_DEADLINE_EXCEEDED = -10,
    AR_ERROR_RESOURCE_EXHAUSTED = -11,
    AR_ERROR_NOT_YET_AVAILABLE = -12,
    AR_ERROR_CAMERA_NOT_AVAILABLE = -13,
    AR_ERROR_ILLEGAL_STATE = -20,
    AR_UNAVAILABLE_ARCORE_NOT_INSTALLED = -100,
    AR_UNAVAILABLE_DEVICE_NOT_COMPATIBLE = -101,
    AR_UNAVAILABLE_APK_TOO_OLD = -103,
    AR_UNAVAILABLE_SDK_TOO_OLD = -104,
    AR_UNAVAILABLE_USER_DECLINED_INSTALLATION = -105,
};

POSABLE_FAKE_AR_ENUM(ArAvailability){
    AR_AVAILABILITY_UNKNOWN_ERROR = 0,
    AR_AVAILABILITY_UNKNOWN_CHECKING = 1,
    AR_AVAILABILITY_UNKNOWN_TIMED_OUT = 2,
    AR_AVAILABILITY_UNSUPPORTED_DEVICE_NOT_CAPABLE = 100,
    AR_AVAILABILITY_SUPPORTED_NOT_INSTALLED = 201,
    AR_AVAILABILITY_SUPPORTED_APK_TOO_OLD = 202,
    AR_AVAILABILITY_SUPPORTED_INSTALLED = 203,
};

POSABLE_FAKE_AR_ENUM(ArInstallStatus){
    AR_INSTALL_STATUS_INSTALLED = 0,
    AR_INSTALL_STATUS_INSTALL_REQUESTED = 1,
};

POSABLE_FAKE_AR_ENUM(ArTrackingState){
    AR_TRACKING_STATE_TRACKING = 0,
    AR_TRACKING_STATE_PAUSED = 1,
    AR_TRACKING_STATE_STOPPED = 2,
};

POSABLE_FAKE_AR_ENUM(ArTrackingFailureReason){
    AR_TRACKING_FAILURE_REASON_NONE = 0,
    AR_TRACKING_FAILURE_REASON_BAD_STATE = 1,
    AR_TRACKING_FAILURE_REASON_INSUFFICIENT_LIGHT = 2,
    AR_TRACKING_FAILURE_REASON_EXCESSIVE_MOTION = 3,
    AR_TRACKING_FAILURE_REASON_INSUFFICIENT_FEATURES = 4,
    AR_TRACKING_FAILURE_REASON_CAMERA_UNAVAILABLE = 5,
};

POSABLE_FAKE_AR_ENUM(ArTrackableType){
    AR_TRACKABLE_BASE_TRACKABLE = 0x41520100,
    AR_TRACKABLE_PLANE = 0x41520101,
    AR_TRACKABLE_POINT = 0x41520102,
    AR_TRACKABLE_NOT_VALID = 0,
};

POSABLE_FAKE_AR_ENUM(ArPlaneFindingMode){
    AR_PLANE_FINDING_MODE_DISABLED = 0,
    AR_PLANE_FINDING_MODE_HORIZONTAL = 1,
    AR_PLANE_FINDING_MODE_VERTICAL = 2,
    AR_PLANE_FINDING_MODE_HORIZONTAL_AND_VERTICAL = 3,
};

POSABLE_FAKE_AR_ENUM(ArLightEstimationMode){
    AR_LIGHT_ESTIMATION_MODE_DISABLED = 0,
    AR_LIGHT_ESTIMATION_MODE_AMBIENT_INTENSITY = 1,
    AR_LIGHT_ESTIMATION_MODE_ENVIRONMENTAL_HDR = 2,
};

POSABLE_FAKE_AR_ENUM(ArLightEstimateState){
    AR_LIGHT_ESTIMATE_STATE_NOT_VALID = 0,
    AR_LIGHT_ESTIMATE_STATE_VALID = 1,
};

POSABLE_FAKE_AR_ENUM(ArUpdateMode){
    AR_UPDATE_MODE_BLOCKING = 0,
    AR_UPDATE_MODE_LATEST_CAMERA_IMAGE = 1,
};

POSABLE_FAKE_AR_ENUM(ArFocusMode){
    AR_FOCUS_MODE_FIXED = 0,
    AR_FOCUS_MODE_AUTO = 1,
};

POSABLE_FAKE_AR_ENUM(ArImageFormat){
    AR_IMAGE_FORMAT_INVALID = 0,
    AR_IMAGE_FORMAT_YUV_420_888 = 0x23,
};

POSABLE_FAKE_AR_ENUM(ArCoordinates2dType){
    AR_COORDINATES_2D_TEXTURE_TEXELS = 0,
    AR_COORDINATES_2D_TEXTURE_NORMALIZED = 1,
    AR_COORDINATES_2D_IMAGE_PIXELS = 2,
    AR_COORDINATES_2D_IMAGE_NORMALIZED = 3,
    AR_COORDINATES_2D_OPENGL_NORMALIZED_DEVICE_COORDINATES = 6,
    AR_COORDINATES_2D_VIEW = 7,
    AR_COORDINATES_2D_VIEW_NORMALIZED = 8,
};

#undef POSABLE_FAKE_AR_ENUM

// Installation (Google Play Services for AR). `env` is the JNIEnv*, `context` / `activity` a
// jobject.
void ArCoreApk_checkAvailability(void* env, void* context, ArAvailability* out_availability);
ArStatus ArCoreApk_requestInstall(void* env, void* application_activity,
                                  int32_t user_requested_install,
                                  ArInstallStatus* out_install_status);

// Session and configuration.
ArStatus ArSession_create(void* env, void* context, ArSession** out_session_pointer);
void ArSession_destroy(ArSession* session);
void ArConfig_create(const ArSession* session, ArConfig** out_config);
void ArConfig_destroy(ArConfig* config);
void ArConfig_setPlaneFindingMode(const ArSession* session, ArConfig* config,
                                  ArPlaneFindingMode plane_finding_mode);
void ArConfig_setLightEstimationMode(const ArSession* session, ArConfig* config,
                                     ArLightEstimationMode light_estimation_mode);
void ArConfig_setUpdateMode(const ArSession* session, ArConfig* config, ArUpdateMode update_mode);
void ArConfig_setFocusMode(const ArSession* session, ArConfig* config, ArFocusMode focus_mode);
ArStatus ArSession_configure(ArSession* session, const ArConfig* config);
ArStatus ArSession_resume(ArSession* session);
ArStatus ArSession_pause(ArSession* session);
void ArSession_setDisplayGeometry(ArSession* session, int32_t rotation, int32_t width,
                                  int32_t height);
void ArSession_setCameraTextureName(ArSession* session, uint32_t texture_id);
ArStatus ArSession_update(ArSession* session, ArFrame* out_frame);
void ArSession_getAllTrackables(const ArSession* session, ArTrackableType filter_type,
                                ArTrackableList* out_trackable_list);

// Frames.
void ArFrame_create(const ArSession* session, ArFrame** out_frame);
void ArFrame_destroy(ArFrame* frame);
void ArFrame_getTimestamp(const ArSession* session, const ArFrame* frame,
                          int64_t* out_timestamp_ns);
void ArFrame_getDisplayGeometryChanged(const ArSession* session, const ArFrame* frame,
                                       int32_t* out_geometry_changed);
void ArFrame_transformCoordinates2d(const ArSession* session, const ArFrame* frame,
                                    ArCoordinates2dType input_coordinates,
                                    int32_t number_of_vertices, const float* vertices_2d,
                                    ArCoordinates2dType output_coordinates, float* out_vertices_2d);
void ArFrame_acquireCamera(const ArSession* session, const ArFrame* frame, ArCamera** out_camera);
ArStatus ArFrame_acquireCameraImage(ArSession* session, ArFrame* frame, ArImage** out_image);
void ArFrame_getLightEstimate(const ArSession* session, const ArFrame* frame,
                              ArLightEstimate* out_light_estimate);
void ArFrame_hitTest(const ArSession* session, const ArFrame* frame, float pixel_x, float pixel_y,
                     ArHitResultList* hit_result_list);

// The camera.
void ArCamera_getPose(const ArSession* session, const ArCamera* camera, ArPose* out_pose);
void ArCamera_getTrackingState(const ArSession* session, const ArCamera* camera,
                               ArTrackingState* out_tracking_state);
void ArCamera_getTrackingFailureReason(const ArSession* session, const ArCamera* camera,
                                       ArTrackingFailureReason* out_tracking_failure_reason);
void ArCamera_getImageIntrinsics(const ArSession* session, const ArCamera* camera,
                                 ArCameraIntrinsics* out_camera_intrinsics);
void ArCamera_getTextureIntrinsics(const ArSession* session, const ArCamera* camera,
                                   ArCameraIntrinsics* out_camera_intrinsics);
void ArCamera_release(ArCamera* camera);

void ArCameraIntrinsics_create(const ArSession* session,
                               ArCameraIntrinsics** out_camera_intrinsics);
void ArCameraIntrinsics_destroy(ArCameraIntrinsics* camera_intrinsics);
void ArCameraIntrinsics_getFocalLength(const ArSession* session,
                                       const ArCameraIntrinsics* intrinsics, float* out_fx,
                                       float* out_fy);
void ArCameraIntrinsics_getPrincipalPoint(const ArSession* session,
                                          const ArCameraIntrinsics* intrinsics, float* out_cx,
                                          float* out_cy);
void ArCameraIntrinsics_getImageDimensions(const ArSession* session,
                                           const ArCameraIntrinsics* intrinsics, int32_t* out_width,
                                           int32_t* out_height);

// Poses: `pose_raw` is qx, qy, qz, qw, tx, ty, tz (NULL: identity); the matrix is column-major.
void ArPose_create(const ArSession* session, const float* pose_raw, ArPose** out_pose);
void ArPose_destroy(ArPose* pose);
void ArPose_getMatrix(const ArSession* session, const ArPose* pose,
                      float* out_matrix_col_major_4x4);

// The CPU image (YUV_420_888: planes 0 Y, 1 U (Cb), 2 V (Cr)).
void ArImage_getWidth(const ArSession* session, const ArImage* image, int32_t* out_width);
void ArImage_getHeight(const ArSession* session, const ArImage* image, int32_t* out_height);
void ArImage_getFormat(const ArSession* session, const ArImage* image, ArImageFormat* out_format);
void ArImage_getNumberOfPlanes(const ArSession* session, const ArImage* image,
                               int32_t* out_num_planes);
void ArImage_getPlaneData(const ArSession* session, const ArImage* image, int32_t plane_index,
                          const uint8_t** out_data, int32_t* out_data_length);
void ArImage_getPlaneRowStride(const ArSession* session, const ArImage* image, int32_t plane_index,
                               int32_t* out_row_stride);
void ArImage_getPlanePixelStride(const ArSession* session, const ArImage* image,
                                 int32_t plane_index, int32_t* out_pixel_stride);
void ArImage_release(ArImage* image);

// Light estimation.
void ArLightEstimate_create(const ArSession* session, ArLightEstimate** out_light_estimate);
void ArLightEstimate_destroy(ArLightEstimate* light_estimate);
void ArLightEstimate_getState(const ArSession* session, const ArLightEstimate* light_estimate,
                              ArLightEstimateState* out_light_estimate_state);
void ArLightEstimate_getPixelIntensity(const ArSession* session,
                                       const ArLightEstimate* light_estimate,
                                       float* out_pixel_intensity);
void ArLightEstimate_getColorCorrection(const ArSession* session,
                                        const ArLightEstimate* light_estimate,
                                        float* out_color_correction_4);

// Trackables and planes.
void ArTrackableList_create(const ArSession* session, ArTrackableList** out_trackable_list);
void ArTrackableList_destroy(ArTrackableList* trackable_list);
void ArTrackableList_getSize(const ArSession* session, const ArTrackableList* trackable_list,
                             int32_t* out_size);
void ArTrackableList_acquireItem(const ArSession* session, const ArTrackableList* trackable_list,
                                 int32_t index, ArTrackable** out_trackable);
void ArTrackable_getType(const ArSession* session, const ArTrackable* trackable,
                         ArTrackableType* out_trackable_type);
void ArTrackable_getTrackingState(const ArSession* session, const ArTrackable* trackable,
                                  ArTrackingState* out_tracking_state);
void ArTrackable_release(ArTrackable* trackable);
void ArPlane_acquireSubsumedBy(const ArSession* session, const ArPlane* plane,
                               ArPlane** out_subsumed_by);
void ArPlane_getCenterPose(const ArSession* session, const ArPlane* plane, ArPose* out_pose);
void ArPlane_getExtentX(const ArSession* session, const ArPlane* plane, float* out_extent_x);
void ArPlane_getExtentZ(const ArSession* session, const ArPlane* plane, float* out_extent_z);
void ArPlane_isPoseInPolygon(const ArSession* session, const ArPlane* plane, const ArPose* pose,
                             int32_t* out_pose_in_polygon);

// Hit tests.
void ArHitResultList_create(const ArSession* session, ArHitResultList** out_hit_result_list);
void ArHitResultList_destroy(ArHitResultList* hit_result_list);
void ArHitResultList_getSize(const ArSession* session, const ArHitResultList* hit_result_list,
                             int32_t* out_size);
void ArHitResultList_getItem(const ArSession* session, const ArHitResultList* hit_result_list,
                             int32_t index, ArHitResult* out_hit_result);
void ArHitResult_create(const ArSession* session, ArHitResult** out_hit_result);
void ArHitResult_destroy(ArHitResult* hit_result);
void ArHitResult_getDistance(const ArSession* session, const ArHitResult* hit_result,
                             float* out_distance);
void ArHitResult_getHitPose(const ArSession* session, const ArHitResult* hit_result,
                            ArPose* out_pose);
void ArHitResult_acquireTrackable(const ArSession* session, const ArHitResult* hit_result,
                                  ArTrackable** out_trackable);

#ifdef __cplusplus
}  // extern "C"

// The reference's C++ conversions between a plane and its trackable (the same object).
inline ArPlane* ArAsPlane(ArTrackable* trackable) {
  return static_cast<ArPlane*>(static_cast<void*>(trackable));
}
inline ArTrackable* ArAsTrackable(ArPlane* plane) {
  return static_cast<ArTrackable*>(static_cast<void*>(plane));
}
#endif
