# End to end: the `posable` simulator run headless over the bundled session with gesture scripts.
if(TARGET posable)
  find_library(POSABLE_STB_LIBRARY stb REQUIRED)
  posable_add_test(simulator_tests SOURCES simulator_test.cpp kill_test.cpp phone_view_test.cpp
    LIBS posable::simulator nlohmann_json::nlohmann_json ${POSABLE_STB_LIBRARY})
  target_include_directories(simulator_tests PRIVATE /usr/include/stb)
  target_compile_definitions(simulator_tests PRIVATE POSABLE_SIMULATOR="$<TARGET_FILE:posable>")
  add_dependencies(simulator_tests posable)
endif()
