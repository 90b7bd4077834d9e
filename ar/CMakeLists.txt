# posable::ar: camera frames as plain data, the PoseSource interface, session format, conventions,
# the hit test onto planes. The camera model, GLM, nlohmann_json and fast_float only; OpenCV lives
# in the replay and marker targets, device SDKs in the bridges, which only the iOS and Android
# builds compile.
file(GLOB ar_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_ar ${ar_sources})
add_library(posable::ar ALIAS posable_ar)
target_include_directories(posable_ar PUBLIC include PRIVATE src)
target_link_libraries(posable_ar PUBLIC posable::base posable::camera glm::glm
  PRIVATE posable_warnings nlohmann_json::nlohmann_json FastFloat::fast_float)

# The bridges. ARKit's conversion to frames is plain C++ built everywhere (tested on the
# desktop); its Objective-C++ reader only on iOS. The ARCore bridge builds on Android against the
# SDK and, with the tests, on the desktop against the fake ARCore API (tests/sdk/arcore).
add_subdirectory(arkit)
if(ANDROID OR (POSABLE_TESTS AND NOT IOS))
  add_subdirectory(arcore)
endif()
if(POSABLE_DESKTOP AND NOT IOS AND NOT ANDROID)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d aruco)

  # OpenCV image conversion, calibration and board files, shared by the replay and marker targets.
  add_library(posable_ar_opencv STATIC opencv/image_convert.cpp)
  target_include_directories(posable_ar_opencv PUBLIC opencv)
  target_link_libraries(posable_ar_opencv PUBLIC posable::ar opencv_core opencv_imgproc
    PRIVATE posable_warnings)

  # posable::ar_replay: replay of recorded sessions (video or images + poses) and the recorder.
  file(GLOB ar_replay_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/replay/src/*.cpp)
  add_library(posable_ar_replay ${ar_replay_sources})
  add_library(posable::ar_replay ALIAS posable_ar_replay)
  target_include_directories(posable_ar_replay PUBLIC replay/include PRIVATE replay/src)
  target_link_libraries(posable_ar_replay PUBLIC posable::ar
    PRIVATE posable_warnings posable_ar_opencv opencv_imgcodecs opencv_videoio opencv_calib3d)

  # posable::ar_marker: live camera pose from a printed ArUco board (webcam or any video).
  file(GLOB ar_marker_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/marker/src/*.cpp)
  add_library(posable_ar_marker ${ar_marker_sources})
  add_library(posable::ar_marker ALIAS posable_ar_marker)
  target_include_directories(posable_ar_marker PUBLIC marker/include PRIVATE marker/src)
  target_link_libraries(posable_ar_marker PUBLIC posable::ar
    PRIVATE posable_warnings posable_ar_opencv opencv_videoio opencv_calib3d opencv_aruco
    nlohmann_json::nlohmann_json FastFloat::fast_float)

  # posable-record: records any desktop source into the session format.
  add_executable(posable-record tools/record.cpp)
  target_link_libraries(posable-record PRIVATE posable::ar_replay posable::ar_marker
    posable_warnings)
endif()
