# posable::posing: touch gestures to pose edits (picking, camera-plane translate with push/pull,
# camera-axis rotate about the parent, two-finger twist, undo history). Headless: scene, camera
# and GLM.
file(GLOB posing_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_posing ${posing_sources})
add_library(posable::posing ALIAS posable_posing)
target_include_directories(posable_posing PUBLIC include PRIVATE src)
target_link_libraries(posable_posing PUBLIC posable::scene posable::camera glm::glm
  PRIVATE posable_warnings)
