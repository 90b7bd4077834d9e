posable_add_test(base_tests SOURCES atomic_file_test.cpp huge_page_heap_test.cpp result_test.cpp
  LIBS posable::base)

# huge_page_heap_probe: a program that restarts with the huge-page heap and prints how it ran.
add_executable(huge_page_heap_probe huge_page_heap_probe.cpp)
target_link_libraries(huge_page_heap_probe PRIVATE posable::base posable_warnings)
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " probe_emulator)
target_compile_definitions(base_tests PRIVATE POSABLE_PROBE="$<TARGET_FILE:huge_page_heap_probe>"
  POSABLE_EMULATOR="${probe_emulator}" $<$<BOOL:${CMAKE_CROSSCOMPILING_EMULATOR}>:POSABLE_EMULATED>)
add_dependencies(base_tests huge_page_heap_probe)
