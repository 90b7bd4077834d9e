file(GLOB posing_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
posable_add_test(posing_tests SOURCES ${posing_test_sources} LIBS posable::posing)
