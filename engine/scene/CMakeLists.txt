# posable::scene: model, skeleton, skin and pose as plain data; CPU skinning; import and export.
find_package(PkgConfig REQUIRED)
pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)

file(GLOB scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_scene ${scene_sources})
add_library(posable::scene ALIAS posable_scene)
target_include_directories(posable_scene PUBLIC include PRIVATE src)
target_link_libraries(posable_scene PUBLIC glm::glm
  PRIVATE posable_warnings TinyGLTF::TinyGLTF OpenMeshCore nlohmann_json::nlohmann_json
  PkgConfig::stb)
# GCC 12 at -O3 reports false maybe-uninitialized warnings inside OpenMesh's property templates.
set_source_files_properties(src/mesh_import.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
