# posable::camera tests: intrinsics, display transform, projection, rays. Pure math, no GL. With
# OpenCV present (the desktop build) projection is also checked against cv::projectPoints.
set(camera_test_sources display_test.cpp camera_test.cpp)
set(camera_test_libs posable::camera)
find_package(OpenCV 4 QUIET COMPONENTS core calib3d)
if(OpenCV_FOUND)
  list(APPEND camera_test_sources opencv_projection_test.cpp)
  list(APPEND camera_test_libs opencv_core opencv_calib3d)
endif()
posable_add_test(camera_tests SOURCES ${camera_test_sources} LIBS ${camera_test_libs})
if(OpenCV_FOUND)
  target_include_directories(camera_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
