# posable::rigging: mesh preparation, sphere-mesh collapse history, skeleton, bone-heat weights.
# Pure geometry and numerics: Eigen, Embree and the standard library only.
file(GLOB rigging_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_rigging ${rigging_sources})
add_library(posable::rigging ALIAS posable_rigging)
target_include_directories(posable_rigging PUBLIC include PRIVATE src)
target_link_libraries(posable_rigging PUBLIC Eigen3::Eigen PRIVATE posable_warnings embree
  METIS::METIS Threads::Threads)
