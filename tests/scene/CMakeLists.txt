# posable::scene tests: every *_test.cpp here joins one executable. The tests read tinygltf
# directly to check exported files independently of Posable's own reader.
file(GLOB scene_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
posable_add_test(scene_tests SOURCES ${scene_test_sources} tube_model.cpp
  LIBS posable::scene TinyGLTF::TinyGLTF)
