# posable::camera tests: intrinsics, display transform, projection, rays. Pure math, no GL. The
# desktop build (the one with OpenCV) also checks projection against cv::projectPoints; OpenCV
# may be installed where it cannot be linked (libc++ or arm64 builds), so being found is not enough.
set(camera_test_sources display_test.cpp camera_test.cpp)
set(camera_test_libs posable::camera)
if(POSABLE_DESKTOP)
  find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)
  list(APPEND camera_test_sources opencv_projection_test.cpp)
  list(APPEND camera_test_libs opencv_core opencv_calib3d)
endif()
posable_add_test(camera_tests SOURCES ${camera_test_sources} LIBS ${camera_test_libs})
if(POSABLE_DESKTOP)
  target_include_directories(camera_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
