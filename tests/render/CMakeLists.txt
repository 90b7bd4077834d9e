# GL tests run headless through EGL; CTest runs them under `xvfb-run -a`. OpenCV is used only
# here, as the independent reference for where points project; builds without the desktop parts
# (libc++, arm64) have no OpenCV and leave that comparison out.
find_library(POSABLE_STB_LIBRARY stb REQUIRED)
file(GLOB render_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# EGL directly too: the camera-texture test shares a texture through an EGLImage, as Android does.
find_package(OpenGL REQUIRED COMPONENTS EGL)
set(render_test_libs posable::render posable::scene posable::ar OpenGL::EGL ${POSABLE_STB_LIBRARY})
if(POSABLE_DESKTOP)
  find_package(OpenCV REQUIRED COMPONENTS core calib3d)
  list(APPEND render_test_libs opencv_core opencv_calib3d)
else()
  list(FILTER render_test_sources EXCLUDE REGEX "/projection_test\\.cpp$")
endif()
posable_add_test(render_tests
  SOURCES ${render_test_sources} render_test_support.cpp golden_scenes.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../scene/tube_model.cpp
  LIBS ${render_test_libs})
if(POSABLE_DESKTOP)
  target_include_directories(render_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
