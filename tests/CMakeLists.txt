# One test executable per module, mirroring the source tree; benchmarks under bench/.
set(POSABLE_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(POSABLE_ASSETS ${PROJECT_SOURCE_DIR}/assets)

# posable_add_test(NAME module SOURCES ... LIBS ...): one GoogleTest executable, run through CTest.
function(posable_add_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} posable_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    POSABLE_TEST_DATA="${POSABLE_TEST_DATA}" POSABLE_ASSETS="${POSABLE_ASSETS}"
    POSABLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# Stand-ins for the device SDKs (the fake ARCore C API), which the bridge tests link.
if(NOT ANDROID AND NOT IOS)
  add_subdirectory(sdk)
endif()

# Each test folder with the target it tests; folders whose target this build leaves out (the
# simulator without POSABLE_DESKTOP) are skipped.
set(tested_targets base posable::base rigging posable::rigging camera posable::camera
  scene posable::scene
  render posable::render
  ar posable::ar posing posable::posing editor posable::editor cli posable-rig
  app posable::app simulator posable::simulator mobile posable::mobile)
while(tested_targets)
  list(POP_FRONT tested_targets module target)
  if(TARGET ${target} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endwhile()
if(TARGET posable::editor)
  add_subdirectory(fuzz)
endif()
if(POSABLE_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
