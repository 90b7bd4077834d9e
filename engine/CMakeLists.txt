add_subdirectory(scene)
if(POSABLE_DESKTOP)
  add_subdirectory(render)
endif()
