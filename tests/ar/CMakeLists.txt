# ar_tests: conventions, session format and hit test (GLM only); with the desktop build
# also replay, marker tracking, recording and the session generator (OpenCV).
# Also the device bridges: the shared conversion (YUV, frame assembly), ARKit's C++ half, and the
# ARCore bridge through the fake ARCore API (tests/sdk/arcore).
set(ar_test_sources conventions_test.cpp hit_test_test.cpp session_test.cpp yuv_test.cpp
  device_frame_test.cpp arkit_frames_test.cpp)
set(ar_test_libs posable::ar posable::ar_arkit_frames)
if(TARGET posable::ar_arcore)
  list(APPEND ar_test_sources arcore_bridge_test.cpp)
  list(APPEND ar_test_libs posable::ar_arcore posable_fake_arcore)
endif()
if(TARGET posable::ar_replay AND TARGET posable::ar_marker)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d aruco)
  # The session generator, shared with the benchmarks.
  add_library(posable_ar_testkit STATIC session_generator.cpp)
  target_include_directories(posable_ar_testkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(posable_ar_testkit PUBLIC posable::ar posable::ar_marker posable::ar_replay
    opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio opencv_aruco PRIVATE posable_warnings)
  list(APPEND ar_test_sources replay_test.cpp marker_test.cpp marker_files_test.cpp generator_test.cpp
    recorder_test.cpp)
  if(TARGET posable::ar_arcore)
    list(APPEND ar_test_sources bridge_replay_test.cpp)
  endif()
  list(APPEND ar_test_libs posable_ar_testkit opencv_calib3d)
endif()
posable_add_test(ar_tests SOURCES ${ar_test_sources} LIBS ${ar_test_libs})
if(TARGET posable_ar_testkit)
  target_compile_definitions(posable_ar_testkit PRIVATE POSABLE_TEST_DATA="${POSABLE_TEST_DATA}")
endif()
