# posable-rig: rigs any mesh file into a skinned GLB from the command line.
add_executable(posable-rig posable_rig.cpp rig_report.cpp)
target_link_libraries(posable-rig PRIVATE posable::base posable::editor posable::scene
  posable::rigging nlohmann_json::nlohmann_json posable_warnings)
if(TARGET posable::render)
  target_link_libraries(posable-rig PRIVATE posable::render)
  target_compile_definitions(posable-rig PRIVATE POSABLE_HAVE_RENDER=1)
endif()
install(TARGETS posable-rig)
