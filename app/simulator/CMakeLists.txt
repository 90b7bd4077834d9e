# posable::simulator: the desktop side of the simulator around the app core: command-line
# parsing, opening a replayed session or a marker board as the camera, the free camera, gesture
# scripts and the headless frame loop. platform/desktop owns the window.
file(GLOB simulator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_simulator STATIC ${simulator_sources})
add_library(posable::simulator ALIAS posable_simulator)
target_include_directories(posable_simulator PUBLIC include PRIVATE src)
target_link_libraries(posable_simulator PUBLIC posable::app
  PRIVATE posable_warnings posable::ar_replay posable::ar_marker nlohmann_json::nlohmann_json)
target_compile_definitions(posable_simulator PRIVATE
  POSABLE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
