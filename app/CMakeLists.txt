# app/: posing math, the editing session, the app core every platform drives, the posable-rig
# CLI and the desktop simulator.
add_subdirectory(posing)
add_subdirectory(editor)
add_subdirectory(cli)
if(TARGET posable::render)
  add_subdirectory(core)
endif()
if(POSABLE_DESKTOP)
  add_subdirectory(simulator)
endif()
