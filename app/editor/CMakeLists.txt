# posable::editor: the editing session around a model: rigging it, posing it, exporting it.
file(GLOB editor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_editor ${editor_sources})
add_library(posable::editor ALIAS posable_editor)
target_include_directories(posable_editor PUBLIC include PRIVATE src)
target_link_libraries(posable_editor PUBLIC posable::scene posable::rigging posable::posing
  posable::ar Threads::Threads PRIVATE posable_warnings nlohmann_json::nlohmann_json)
