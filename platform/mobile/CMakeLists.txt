# posable::mobile: what the Android and iOS shells share that needs no OS, as plain C++ tested on
# the desktop: touches to the core's touch events, screen density, view geometry (camera image
# rotation, safe areas), the lifecycle state machines that say when to call the app core and the
# AR session, the bundled assets as a folder, picked documents and exports.
file(GLOB mobile_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_mobile STATIC ${mobile_sources})
add_library(posable::mobile ALIAS posable_mobile)
target_include_directories(posable_mobile PUBLIC include)
target_link_libraries(posable_mobile PUBLIC posable::app posable::posing glm::glm
  PRIVATE posable::base posable_warnings)
