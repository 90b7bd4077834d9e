# The libraries the phone builds need, which a phone has no packages of. Their sources are fetched
# at the releases Debian 12 packages for the desktop build (so both builds compile the same code)
# and built with the app, pinned by commit. The top-level CMakeLists.txt includes this file for
# ANDROID and IOS before its find_package() calls, which then find what is made here through
# CMake's package redirects (CMAKE_FIND_PACKAGE_REDIRECTS_DIR, CMake 3.24 and later).
#
# FETCHCONTENT_SOURCE_DIR_<NAME> points any of them at a local copy instead (offline builds).
include(FetchContent)

# find_package(<name>) finds the targets made below, at this version.
function(posable_provide_package name version)
  string(TOLOWER ${name} lower)
  file(WRITE ${CMAKE_FIND_PACKAGE_REDIRECTS_DIR}/${lower}-config.cmake
    "# Made by platform/phone_dependencies.cmake; the targets exist already.\n")
  file(WRITE ${CMAKE_FIND_PACKAGE_REDIRECTS_DIR}/${lower}-config-version.cmake
    "set(PACKAGE_VERSION ${version})\nset(PACKAGE_VERSION_COMPATIBLE TRUE)\n"
    "if(PACKAGE_FIND_VERSION VERSION_EQUAL PACKAGE_VERSION)\n  set(PACKAGE_VERSION_EXACT TRUE)\nendif()\n")
endfunction()

# Header-only and small libraries: fetched, not added as subprojects (SOURCE_SUBDIR names a
# folder they do not have), their targets made here.
FetchContent_Declare(posable_eigen GIT_REPOSITORY https://gitlab.com/libeigen/eigen.git
  GIT_TAG 3.4.0
  SOURCE_SUBDIR none)
FetchContent_Declare(posable_glm GIT_REPOSITORY https://github.com/g-truc/glm.git
  GIT_TAG bf71a834948186f4097caa076cd2663c69a10e1e  # 0.9.9.8
  SOURCE_SUBDIR none)
FetchContent_Declare(posable_fast_float GIT_REPOSITORY https://github.com/fastfloat/fast_float.git
  GIT_TAG 7a6fe5ee799bc5583b9f8ac62966b15d669bed0f  # v3.9.0
  SOURCE_SUBDIR none)
FetchContent_Declare(posable_json GIT_REPOSITORY https://github.com/nlohmann/json.git
  GIT_TAG bc889afb4c5bf1c0d8ee29ef35eaaf4c8bef8a5d  # v3.11.2
  SOURCE_SUBDIR none)
FetchContent_Declare(posable_tinygltf GIT_REPOSITORY https://github.com/syoyo/tinygltf.git
  GIT_TAG 584f1dfbe4f11c1e8209e5bf8b44858bafadf812  # v2.7.0
  SOURCE_SUBDIR none)
FetchContent_Declare(posable_stb GIT_REPOSITORY https://github.com/nothings/stb.git
  GIT_TAG 8b5f1f37b5b75829fc72d38e7b5d4bcbf8a26d55  # Debian's 0.0~git20220908.8b5f1f3
  SOURCE_SUBDIR none)
FetchContent_Declare(posable_metis GIT_REPOSITORY https://github.com/KarypisLab/METIS.git
  GIT_TAG 22008804e8c9b78893ae10a94c0d8b4b592438b4  # v5.1.1-DistDGL-v0.5 (Debian: 5.1.0)
  SOURCE_SUBDIR none)
FetchContent_Declare(posable_gklib GIT_REPOSITORY https://github.com/KarypisLab/GKlib.git
  GIT_TAG 3eabb216ac97e11ce7e7a9b90f4c90778d9e7c18  # METIS-v5.1.1-DistDGL-0.5
  SOURCE_SUBDIR none)
FetchContent_MakeAvailable(posable_eigen posable_glm posable_fast_float posable_json
  posable_tinygltf posable_stb posable_metis posable_gklib)

add_library(Eigen3::Eigen INTERFACE IMPORTED GLOBAL)
target_include_directories(Eigen3::Eigen INTERFACE ${posable_eigen_SOURCE_DIR})
posable_provide_package(Eigen3 3.4.0)

add_library(glm::glm INTERFACE IMPORTED GLOBAL)
target_include_directories(glm::glm INTERFACE ${posable_glm_SOURCE_DIR})
posable_provide_package(glm 0.9.9.8)

add_library(FastFloat::fast_float INTERFACE IMPORTED GLOBAL)
target_include_directories(FastFloat::fast_float INTERFACE ${posable_fast_float_SOURCE_DIR}/include)
posable_provide_package(FastFloat 3.9.0)

add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED GLOBAL)
target_include_directories(nlohmann_json::nlohmann_json INTERFACE
  ${posable_json_SOURCE_DIR}/single_include)
posable_provide_package(nlohmann_json 3.11.2)

# stb's image reader and writer, compiled once (Debian ships them as libstb). The desktop's
# pkg-config target and library names stand for it, so engine/ needs no phone branch.
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/phone_dependencies/stb.c CONTENT
  "#define STB_IMAGE_IMPLEMENTATION\n#include <stb_image.h>\n#define STB_IMAGE_WRITE_IMPLEMENTATION\n#include <stb_image_write.h>\n")
add_library(posable_stb STATIC ${CMAKE_BINARY_DIR}/phone_dependencies/stb.c)
# Included as <stb_image.h> and, as Debian also installs them, <stb/stb_image.h>.
foreach(header stb_image.h stb_image_write.h)
  configure_file(${posable_stb_SOURCE_DIR}/${header}
    ${CMAKE_BINARY_DIR}/phone_dependencies/include/stb/${header} COPYONLY)
endforeach()
target_include_directories(posable_stb SYSTEM PUBLIC ${posable_stb_SOURCE_DIR}
  ${CMAKE_BINARY_DIR}/phone_dependencies/include)
add_library(PkgConfig::stb ALIAS posable_stb)
set(POSABLE_STB_LIBRARY posable_stb CACHE STRING "stb, built with the phone app" FORCE)

# TinyGLTF's implementation, compiled once as Debian's library is, over the nlohmann JSON and stb
# above; only its header is on the include path (not the copies of json.hpp and stb it carries).
configure_file(${posable_tinygltf_SOURCE_DIR}/tiny_gltf.h
  ${CMAKE_BINARY_DIR}/phone_dependencies/tinygltf/tiny_gltf.h COPYONLY)
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/phone_dependencies/tiny_gltf.cpp CONTENT
  "#include <nlohmann/json.hpp>\n#include <stb_image.h>\n#include <stb_image_write.h>\n#define TINYGLTF_NO_INCLUDE_JSON\n#define TINYGLTF_NO_INCLUDE_STB_IMAGE\n#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE\n#define TINYGLTF_IMPLEMENTATION\n#include <tiny_gltf.h>\n")
add_library(posable_tinygltf STATIC ${CMAKE_BINARY_DIR}/phone_dependencies/tiny_gltf.cpp)
target_include_directories(posable_tinygltf SYSTEM PUBLIC
  ${CMAKE_BINARY_DIR}/phone_dependencies/tinygltf)
target_link_libraries(posable_tinygltf PUBLIC nlohmann_json::nlohmann_json PRIVATE posable_stb)
add_library(TinyGLTF::TinyGLTF ALIAS posable_tinygltf)
posable_provide_package(TinyGLTF 2.7.0)

# METIS and its GKlib, compiled here: their own build wants a configure step of their Makefile.
# 32-bit indices and reals, as Debian's.
file(GLOB posable_metis_sources ${posable_metis_SOURCE_DIR}/libmetis/*.c
  ${posable_gklib_SOURCE_DIR}/*.c)
add_library(metis STATIC ${posable_metis_sources})
target_include_directories(metis SYSTEM PUBLIC ${posable_metis_SOURCE_DIR}/include
  PRIVATE ${posable_metis_SOURCE_DIR}/libmetis ${posable_gklib_SOURCE_DIR})
target_compile_definitions(metis PUBLIC IDXTYPEWIDTH=32 REALTYPEWIDTH=32
  PRIVATE LINUX _FILE_OFFSET_BITS=64 NDEBUG NDEBUG2 HAVE_GETLINE)
set_target_properties(metis PROPERTIES C_STANDARD 99)
target_compile_options(metis PRIVATE -fno-strict-aliasing -w)

# Embree 3, the ray queries of rigging, on ARM through its NEON translation of SSE (sse2neon):
# triangles only, its own task scheduler, no ISPC, a static library.
FetchContent_Declare(posable_embree GIT_REPOSITORY https://github.com/embree/embree.git
  GIT_TAG 698442324ccddd11725fb8875275dc1384f7fb40  # v3.13.5
  SYSTEM)
foreach(option TUTORIALS ISPC_SUPPORT GEOMETRY_QUAD GEOMETRY_CURVE GEOMETRY_SUBDIVISION
    GEOMETRY_USER GEOMETRY_INSTANCE GEOMETRY_GRID GEOMETRY_POINT)
  set(EMBREE_${option} OFF CACHE BOOL "" FORCE)
endforeach()
set(EMBREE_STATIC_LIB ON CACHE BOOL "" FORCE)
set(EMBREE_TASKING_SYSTEM INTERNAL CACHE STRING "" FORCE)
# Newer clang rejects the vector conversions Embree 3.13's sse2neon makes without this.
set(posable_saved_cxx_flags "${CMAKE_CXX_FLAGS}")
string(APPEND CMAKE_CXX_FLAGS " -flax-vector-conversions=all -w")
FetchContent_MakeAvailable(posable_embree)
set(CMAKE_CXX_FLAGS "${posable_saved_cxx_flags}")
posable_provide_package(embree 3.13.5)

# GL headers and libraries. Android: the NDK's EGL and GLES 3 (the renderer loads its entry points
# at run time; EGL/egl.h and GLES3/gl3.h come with the NDK). iOS has no EGL: the Khronos headers
# stand in so the renderer compiles (gl.h only needs GLES3's types; offscreen.cpp, the EGL
# context of the desktop's headless runs, is never linked into the app), and the app loads GL from
# OpenGLES.framework.
if(ANDROID)
  add_library(OpenGL::EGL INTERFACE IMPORTED GLOBAL)
  set_target_properties(OpenGL::EGL PROPERTIES INTERFACE_LINK_LIBRARIES "EGL;GLESv3")
else()
  FetchContent_Declare(posable_gl_registry GIT_REPOSITORY https://github.com/KhronosGroup/OpenGL-Registry.git
    GIT_TAG a30033d3e812c9bf10094f1010374a6b15e192eb SOURCE_SUBDIR none)
  FetchContent_Declare(posable_egl_registry GIT_REPOSITORY https://github.com/KhronosGroup/EGL-Registry.git
    GIT_TAG 3d7796b3721d93976b6bfe536aa97bbc4bce8667 SOURCE_SUBDIR none)
  FetchContent_MakeAvailable(posable_gl_registry posable_egl_registry)
  add_library(OpenGL::EGL INTERFACE IMPORTED GLOBAL)
  target_include_directories(OpenGL::EGL INTERFACE ${posable_gl_registry_SOURCE_DIR}/api
    ${posable_egl_registry_SOURCE_DIR}/api)
endif()
posable_provide_package(OpenGL 3.0)
