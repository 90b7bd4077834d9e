# posable::scene: model, skeleton, skin and pose as plain data; CPU skinning; import and export.
if(NOT TARGET PkgConfig::stb)  # the phone builds make it (platform/phone_dependencies.cmake)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)
endif()

file(GLOB scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_scene ${scene_sources})
add_library(posable::scene ALIAS posable_scene)
target_include_directories(posable_scene PUBLIC include PRIVATE src)
target_link_libraries(posable_scene PUBLIC posable::base glm::glm
  PRIVATE posable_warnings TinyGLTF::TinyGLTF FastFloat::fast_float nlohmann_json::nlohmann_json
  PkgConfig::stb)
