# posable::app: the app core every platform drives (create / touch / command / frame / pause /
# resume / shutdown) and its Dear ImGui panel, drawn through the renderer. No OpenCV, no GLFW, no
# OS: the platform hands it a pose source, a GL loader and its folders (app/host.h).
#
# Dear ImGui 1.86: Debian's libimgui-dev on the desktop; the phone builds compile the same
# release's sources (ocornut/imgui, tag v1.86), fetched by their CMake.
if(ANDROID OR IOS)
  include(FetchContent)
  FetchContent_Declare(imgui GIT_REPOSITORY https://github.com/ocornut/imgui.git GIT_TAG v1.86)
  FetchContent_MakeAvailable(imgui)
  add_library(posable_imgui STATIC ${imgui_SOURCE_DIR}/imgui.cpp ${imgui_SOURCE_DIR}/imgui_draw.cpp
    ${imgui_SOURCE_DIR}/imgui_tables.cpp ${imgui_SOURCE_DIR}/imgui_widgets.cpp)
  target_include_directories(posable_imgui SYSTEM PUBLIC ${imgui_SOURCE_DIR})
  set(posable_imgui_target posable_imgui)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)
  set(posable_imgui_target PkgConfig::IMGUI)
endif()

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_app STATIC ${app_sources})
add_library(posable::app ALIAS posable_app)
target_include_directories(posable_app PUBLIC include PRIVATE src)
target_link_libraries(posable_app PUBLIC posable::editor posable::render posable::ar
  ${posable_imgui_target} PRIVATE posable_warnings)
