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

# The same floating-point results on every architecture, so that a model rigs the same on a phone
# as on the desktop. Sphere-mesh collapses are ordered by cost, and meshes with symmetric patches
# have collapses whose costs tie up to rounding: a multiply-add fused on one architecture and not
# on another reorders them and gives another rig. So no contraction of a*b+c into one instruction
# (GCC contracts by default where the target has FMA, as arm64 has, clang within an expression),
# and Eigen's NEON code, which fuses multiply-adds explicitly where __ARM_FEATURE_FMA is defined,
# is told the feature is absent (after arm_neon.h, which clang's own intrinsics need it for:
# platform/no_fused_multiply_add.h). x86-64 builds without -march have no FMA and are unaffected.
add_compile_options(-ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|arm)")
  add_compile_options(
    "$<$<COMPILE_LANGUAGE:CXX>:SHELL:-include ${PROJECT_SOURCE_DIR}/platform/no_fused_multiply_add.h>")
endif()

option(POSABLE_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(POSABLE_TESTS "Build the tests" ON)
option(POSABLE_BENCHMARKS "Build the benchmarks (with the tests)" ON)
option(POSABLE_FUZZ "Build a libFuzzer executable per reader (clang; the fuzz preset)" OFF)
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

# METIS (a C library: the fill-reducing ordering of the heat solve) has no CMake package. Debian's
# libmetis-dev cannot be installed for two architectures at once, so a cross build links the target
# architecture's runtime libmetis.so.5 and includes the host's metis.h (the same file in every
# architecture's package). The phones compile it with their other libraries.
if(ANDROID OR IOS)
  add_library(METIS::METIS ALIAS metis)
else()
  find_path(POSABLE_METIS_INCLUDE_DIR metis.h REQUIRED)
  find_library(POSABLE_METIS_LIBRARY NAMES metis libmetis.so.5 REQUIRED)
  add_library(METIS::METIS UNKNOWN IMPORTED)
  set_target_properties(METIS::METIS PROPERTIES IMPORTED_LOCATION ${POSABLE_METIS_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${POSABLE_METIS_INCLUDE_DIR})
endif()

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
