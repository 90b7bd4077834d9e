# posable::rigging: mesh preparation, sphere-mesh collapse history, skeleton, bone-heat weights.
# Pure geometry and numerics: Eigen (with CHOLMOD for the sparse factorization), Embree and the
# standard library only.
file(GLOB rigging_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_rigging ${rigging_sources})
add_library(posable::rigging ALIAS posable_rigging)
target_include_directories(posable_rigging PUBLIC include PRIVATE src)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
target_include_directories(posable_rigging SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(posable_rigging PUBLIC Eigen3::Eigen PRIVATE posable_warnings embree
  ${CHOLMOD_LIBRARY} ${SUITESPARSE_CONFIG_LIBRARY} Threads::Threads)
