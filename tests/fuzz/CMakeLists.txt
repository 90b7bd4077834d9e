# Fuzz targets for every reader of outside data (see fuzz_target.h and the README's "Fuzzing").
#
# Every build compiles them all into fuzz_regression_tests, which replays the inputs that once
# broke them (tests/data/bad/fuzz/). With POSABLE_FUZZ (the `fuzz` preset: clang with libFuzzer,
# AddressSanitizer and UndefinedBehaviorSanitizer) each also becomes an executable of its own,
# fuzz_<name>, which tests/fuzz/run runs.
set(fuzz_targets gltf glb obj ply off stl session_json pose_file frame_times session_state rig)
set(fuzz_libs posable::scene posable::ar posable::editor)
if(TARGET posable::ar_marker)
  list(APPEND fuzz_targets marker_board calibration)
  list(APPEND fuzz_libs posable::ar_marker)
endif()
if(TARGET posable::simulator)
  list(APPEND fuzz_targets script)
  list(APPEND fuzz_libs posable::simulator)
endif()

set(fuzz_sources fuzz_support.cpp)
foreach(t IN LISTS fuzz_targets)
  list(APPEND fuzz_sources ${t}_fuzz.cpp)
endforeach()
posable_add_test(fuzz_regression_tests SOURCES regression_test.cpp ${fuzz_sources}
  LIBS ${fuzz_libs})

if(POSABLE_FUZZ)
  add_custom_target(fuzzers)
  foreach(t IN LISTS fuzz_targets)
    add_executable(fuzz_${t} ${t}_fuzz.cpp fuzz_support.cpp)
    target_compile_definitions(fuzz_${t} PRIVATE POSABLE_LIBFUZZER)
    target_link_libraries(fuzz_${t} PRIVATE ${fuzz_libs} posable_warnings)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers fuzz_${t})
  endforeach()
endif()
