# posable::camera: the one camera model (intrinsics, display transform, projection, unprojection,
# view rays), shared by ar, scene, render and posing. GLM only, so every platform builds it.
file(GLOB camera_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_camera ${camera_sources})
add_library(posable::camera ALIAS posable_camera)
target_include_directories(posable_camera PUBLIC include PRIVATE src)
target_link_libraries(posable_camera PUBLIC glm::glm PRIVATE posable_warnings)
