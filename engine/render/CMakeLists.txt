# posable::render: the OpenGL ES 3.0 / GL 3.3 core renderer, one class per pass under Renderer. GL
# entry points are loaded at run time through a proc-address function (EGL here, the platform's
# own on phones and in the simulator), so the library links EGL only for its headless context.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_library(POSABLE_STB_LIBRARY stb REQUIRED)

file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB render_shaders CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
  ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(render_generated ${CMAKE_CURRENT_BINARY_DIR}/generated/render_shaders.h)
add_custom_command(OUTPUT ${render_generated}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${render_generated}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${render_shaders} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders")

add_library(posable_render ${render_sources} ${render_generated})
add_library(posable::render ALIAS posable_render)
target_include_directories(posable_render PUBLIC include
  PRIVATE src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(posable_render PUBLIC posable::scene posable::camera
  PRIVATE posable_warnings OpenGL::EGL ${POSABLE_STB_LIBRARY})
