# GL tests run headless through EGL; CTest runs them under `xvfb-run -a`. OpenCV is used only
# here, as the independent reference for where points project.
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
find_library(POSABLE_STB_LIBRARY stb REQUIRED)
file(GLOB render_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
posable_add_test(render_tests
  SOURCES ${render_test_sources} render_test_support.cpp golden_scenes.cpp
  LIBS posable::render posable::scene opencv_core opencv_calib3d ${POSABLE_STB_LIBRARY})
target_include_directories(render_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
