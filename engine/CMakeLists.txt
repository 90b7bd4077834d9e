add_subdirectory(base)
add_subdirectory(camera)
add_subdirectory(scene)
add_subdirectory(render)
