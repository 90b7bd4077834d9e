# posable::simulator: the desktop simulator's app side: entry points (init / frame / touch /
# shutdown) that platform/desktop forwards to, the ImGui panel (ImGui core only; the platform owns
# the backends), command-line parsing, gesture scripts and the headless frame loop.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)

file(GLOB simulator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_simulator STATIC ${simulator_sources})
add_library(posable::simulator ALIAS posable_simulator)
target_include_directories(posable_simulator PUBLIC include PRIVATE src)
target_link_libraries(posable_simulator
  PUBLIC posable::editor posable::render posable::ar PkgConfig::IMGUI
  PRIVATE posable_warnings posable::ar_replay posable::ar_marker nlohmann_json::nlohmann_json)
target_compile_definitions(posable_simulator PRIVATE
  POSABLE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
