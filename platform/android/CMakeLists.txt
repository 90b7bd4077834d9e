# The Android app. native/arcore_steps.* is plain C++ over the ARCore bridge, built wherever the
# bridge is (on the desktop against the fake ARCore API, for tests/mobile); the rest is the
# NativeActivity shell, libposable.so, built by the Android build only: Gradle (app/build.gradle)
# runs this project's top-level CMake through externalNativeBuild (see README.md).
add_library(posable_android_ar STATIC native/arcore_steps.cpp)
add_library(posable::android_ar ALIAS posable_android_ar)
target_include_directories(posable_android_ar PUBLIC native)
target_link_libraries(posable_android_ar PUBLIC posable::ar_arcore posable::mobile
  PRIVATE posable_warnings)

if(NOT ANDROID)
  return()
endif()

# The ARCore C API, which ar/arcore uses as arcore::c_api: the header of Google's ARCore SDK for
# Android (libraries/include/arcore_c_api.h of google-ar/arcore-android-sdk, the release that
# matches the com.google.ar:core dependency in app/build.gradle), and libarcore_sdk_c.so, which
# Gradle extracts from that AAR and names in ARCORE_LIBPATH. Without ARCORE_INCLUDE_DIR the header
# is downloaded once, checked against its hash.
set(POSABLE_ARCORE_VERSION 1.53.0)
set(ARCORE_INCLUDE_DIR "" CACHE PATH "Folder with arcore_c_api.h (ARCore SDK libraries/include)")
set(ARCORE_LIBPATH "" CACHE PATH "Folder with <ABI>/libarcore_sdk_c.so, from the ARCore AAR's jni/")
if(NOT ARCORE_INCLUDE_DIR)
  set(ARCORE_INCLUDE_DIR ${CMAKE_BINARY_DIR}/arcore-${POSABLE_ARCORE_VERSION}/include)
  if(NOT EXISTS ${ARCORE_INCLUDE_DIR}/arcore_c_api.h)
    file(DOWNLOAD
      https://raw.githubusercontent.com/google-ar/arcore-android-sdk/v${POSABLE_ARCORE_VERSION}/libraries/include/arcore_c_api.h
      ${ARCORE_INCLUDE_DIR}/arcore_c_api.h
      EXPECTED_HASH SHA256=1c7e5fadd37fac6941433ab25ed8241d3baf049640d624737a286fee1af97a29
      TLS_VERIFY ON)
  endif()
endif()
if(NOT ARCORE_LIBPATH)
  message(FATAL_ERROR "ARCORE_LIBPATH is not set: build the app with Gradle (platform/android), "
    "which extracts libarcore_sdk_c.so from the ARCore AAR and passes its folder")
endif()
add_library(posable_arcore_sdk SHARED IMPORTED GLOBAL)
set_target_properties(posable_arcore_sdk PROPERTIES
  IMPORTED_LOCATION ${ARCORE_LIBPATH}/${ANDROID_ABI}/libarcore_sdk_c.so
  INTERFACE_INCLUDE_DIRECTORIES ${ARCORE_INCLUDE_DIR})
add_library(arcore::c_api ALIAS posable_arcore_sdk)

# NativeActivity's glue, from the NDK.
add_library(posable_native_app_glue STATIC
  ${ANDROID_NDK}/sources/android/native_app_glue/android_native_app_glue.c)
target_include_directories(posable_native_app_glue SYSTEM PUBLIC
  ${ANDROID_NDK}/sources/android/native_app_glue)
target_link_libraries(posable_native_app_glue PUBLIC android log)

add_library(posable SHARED native/android_main.cpp native/egl_window.cpp native/jni_activity.cpp
  native/apk_assets.cpp)
target_link_libraries(posable PRIVATE posable::android_ar posable::mobile posable::app
  posable_native_app_glue EGL GLESv3 android log posable_warnings)
# The glue's entry point is called by the system only: keep it.
target_link_options(posable PRIVATE "LINKER:--undefined=ANativeActivity_onCreate")
