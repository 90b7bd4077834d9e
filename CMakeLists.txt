cmake_minimum_required(VERSION 3.25)
project(posable VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# GLM types are exchanged between modules: one set of GLM options for all of them.
add_compile_definitions(GLM_FORCE_XYZW_ONLY)

option(POSABLE_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(POSABLE_TESTS "Build the tests" ON)
option(POSABLE_BENCHMARKS "Build the benchmarks (with the tests)" ON)
# Everything else (rigging, scene, render, ar without OpenCV, posing, editor, posable-rig) builds
# for the phones too, with libstdc++ or libc++ and for arm64.
option(POSABLE_DESKTOP
  "Build the desktop-only parts: the OpenCV sources (replay, marker, posable-record), the GLFW platform and the simulator"
  ON)
option(POSABLE_CCACHE "Compile through ccache when it is installed" ON)

# ccache, where present, unless a launcher was chosen already. CCACHE_DISABLE=1 in the environment
# turns it off for one build (CI measures cold builds that way).
if(POSABLE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(POSABLE_CCACHE_PROGRAM ccache)
  if(POSABLE_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${POSABLE_CCACHE_PROGRAM})
    set(CMAKE_C_COMPILER_LAUNCHER ${POSABLE_CCACHE_PROGRAM})
  endif()
endif()

# Warnings for the project's own targets only; system headers stay quiet.
add_library(posable_warnings INTERFACE)
target_compile_options(posable_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  $<$<BOOL:${POSABLE_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(FastFloat REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

if(POSABLE_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  if(POSABLE_BENCHMARKS)
    find_package(benchmark QUIET)
  endif()
  include(GoogleTest)
endif()

add_subdirectory(rigging)
add_subdirectory(engine)
add_subdirectory(ar)
add_subdirectory(app)
add_subdirectory(platform)
if(POSABLE_TESTS)
  add_subdirectory(tests)
endif()
