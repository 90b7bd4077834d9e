# app/: posing math, the editing session, the posable-rig CLI and the simulator's entry point.
add_subdirectory(posing)
add_subdirectory(editor)
add_subdirectory(cli)
if(POSABLE_DESKTOP)
  add_subdirectory(simulator)
endif()
