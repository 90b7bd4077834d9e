# The simulator's frame loop at 720p on the bundled model and session (offscreen, EGL):
#   build/<dir>/tests/bench/simulator/simulator_bench [FRAMES]
if(TARGET posable_simulator)
  add_executable(simulator_bench simulator_bench.cpp)
  target_link_libraries(simulator_bench PRIVATE posable::simulator posable::scene posable_warnings)
  target_compile_definitions(simulator_bench PRIVATE POSABLE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
endif()
