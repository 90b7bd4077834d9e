# The desktop simulator `posable`: a GLFW window with a GL 3.3 core context and Dear ImGui's GLFW
# and OpenGL 3 backends, compiled from the sources Debian's libimgui-dev ships, or headless
# through EGL (no window) for tests and benchmarks.
find_package(glfw3 3.3 REQUIRED)
find_path(POSABLE_IMGUI_BACKENDS imgui_impl_glfw.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends /usr/include/imgui/backends
  NO_DEFAULT_PATH)
if(NOT POSABLE_IMGUI_BACKENDS)
  message(FATAL_ERROR "Dear ImGui's backend sources (imgui_impl_glfw.cpp) were not found; "
    "install libimgui-dev")
endif()

# The packaged backends, built as they are (their warnings are not the project's).
add_library(posable_imgui_backends STATIC ${POSABLE_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
  ${POSABLE_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(posable_imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
target_link_libraries(posable_imgui_backends PUBLIC PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
target_compile_options(posable_imgui_backends PRIVATE -w)

add_executable(posable main.cpp glfw_loop.cpp)
target_link_libraries(posable PRIVATE posable::simulator posable_imgui_backends glfw
  posable_warnings)
