# The Android app. native/arcore_steps.* is plain C++ over the ARCore bridge, built wherever the
# bridge is (on the desktop against the fake ARCore API, for tests/mobile); the rest is the
# NativeActivity shell, built by the Android build only (Gradle runs this project's top-level
# CMake through externalNativeBuild; see README.md).
add_library(posable_android_ar STATIC native/arcore_steps.cpp)
add_library(posable::android_ar ALIAS posable_android_ar)
target_include_directories(posable_android_ar PUBLIC native)
target_link_libraries(posable_android_ar PUBLIC posable::ar_arcore posable::mobile
  PRIVATE posable_warnings)
