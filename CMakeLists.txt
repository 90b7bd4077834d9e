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

# The C++ standard library of this build: libstdc++ (GCC's, Debian's default) or LLVM's libc++
# (the Android NDK's and Xcode's; the `libcxx` preset). Debian builds its C++ libraries against
# libstdc++, so those whose interface carries std types (GoogleTest, TinyGLTF) cannot be linked
# from libc++ code; a libc++ build compiles them from the sources Debian ships. Libraries with a C
# interface (Embree, METIS, EGL, stb) and Dear ImGui's core (no std types; Debian's libimgui.a
# needs only the Itanium C++ ABI that libc++abi provides) are linked as packaged.
include(CheckCXXSymbolExists)
check_cxx_symbol_exists(_LIBCPP_VERSION version POSABLE_LIBCXX)

# Phones have no system packages: platform/phone_dependencies.cmake builds the libraries from their
# sources, and the find_package() calls below find those.
if(ANDROID OR IOS)
  include(platform/phone_dependencies.cmake)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(glm REQUIRED)
find_package(FastFloat REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

if(POSABLE_LIBCXX AND NOT (ANDROID OR IOS))  # the phones build it with their other libraries
  # TinyGLTF's implementation is its header compiled once with TINYGLTF_IMPLEMENTATION, as
  # Debian's shared library is; stb (a C library) decodes and encodes its images.
  find_path(POSABLE_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(posable_stb REQUIRED IMPORTED_TARGET stb)
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/third_party/tiny_gltf.cpp
    CONTENT "#define TINYGLTF_IMPLEMENTATION\n#include <tiny_gltf.h>\n")
  add_library(posable_tinygltf STATIC ${CMAKE_BINARY_DIR}/third_party/tiny_gltf.cpp)
  target_include_directories(posable_tinygltf SYSTEM PUBLIC ${POSABLE_TINYGLTF_INCLUDE_DIR})
  target_link_libraries(posable_tinygltf PRIVATE nlohmann_json::nlohmann_json PkgConfig::posable_stb)
  add_library(TinyGLTF::TinyGLTF ALIAS posable_tinygltf)
else()
  find_package(TinyGLTF REQUIRED)
endif()

if(POSABLE_TESTS)
  enable_testing()
  if(POSABLE_LIBCXX)
    # GoogleTest from the sources Debian's googletest package ships (libgtest-dev depends on it).
    set(POSABLE_GTEST_SOURCE_DIR /usr/src/googletest CACHE PATH "GoogleTest's sources")
    set(BUILD_GMOCK OFF CACHE BOOL "")
    set(INSTALL_GTEST OFF CACHE BOOL "")
    add_subdirectory(${POSABLE_GTEST_SOURCE_DIR} ${CMAKE_BINARY_DIR}/third_party/googletest
      EXCLUDE_FROM_ALL SYSTEM)
  else()
    find_package(GTest REQUIRED)
  endif()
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
