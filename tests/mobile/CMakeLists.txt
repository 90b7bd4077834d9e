# What the phone shells share, run on the desktop: touches, density, view geometry, the lifecycle
# state machines (the Android one also against the fake ARCore API, through the bridge, as the
# shell drives it), bundled assets, picked documents and exports.
file(GLOB mobile_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(mobile_test_libs posable::mobile)
if(TARGET posable::android_ar)
  list(APPEND mobile_test_libs posable::android_ar posable_fake_arcore)
else()
  list(FILTER mobile_test_sources EXCLUDE REGEX "arcore_steps_test\\.cpp$")
endif()
posable_add_test(mobile_tests SOURCES ${mobile_test_sources} LIBS ${mobile_test_libs})
