# posable::scene: model, skeleton, skin, pose and camera math as plain data; import and export.
file(GLOB scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_scene ${scene_sources})
add_library(posable::scene ALIAS posable_scene)
target_include_directories(posable_scene PUBLIC include PRIVATE src)
target_link_libraries(posable_scene PUBLIC glm::glm
  PRIVATE posable_warnings TinyGLTF::TinyGLTF OpenMeshCore nlohmann_json::nlohmann_json)
target_compile_definitions(posable_scene PUBLIC GLM_FORCE_XYZW_ONLY)
