# Writes a C++ header holding every shader source as a raw string literal, so the renderer needs
# no files at run time (phones have no shader folder). Run by CMake at build time:
#   cmake -DSHADER_DIR=... -DOUTPUT=... -P embed_shaders.cmake
file(GLOB shader_files ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag ${SHADER_DIR}/*.glsl)
list(SORT shader_files)
set(content "#pragma once\n// Generated from shaders/ by engine/render/embed_shaders.cmake; do not edit.\n\n")
string(APPEND content "namespace posable::render::shaders {\n\n")
foreach(file ${shader_files})
  get_filename_component(name ${file} NAME)
  string(REPLACE "." "_" symbol ${name})
  file(READ ${file} source)
  string(APPEND content "inline constexpr const char* ${symbol} = R\"posable_glsl(${source})posable_glsl\";\n\n")
endforeach()
string(APPEND content "}  // namespace posable::render::shaders\n")
# Rewrite only when the text changed, so an unchanged shader set does not rebuild the renderer.
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT "${old}" STREQUAL "${content}")
  file(WRITE ${OUTPUT} "${content}")
endif()
