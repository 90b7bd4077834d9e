# posable-rig end to end (the executable on real and broken files) and the rigging of every
# sample model through the editor's model_rig.
posable_add_test(cli_tests SOURCES posable_rig_test.cpp sample_rigs_test.cpp
  LIBS posable::editor posable::scene posable::rigging nlohmann_json::nlohmann_json)
# A cross build runs posable-rig through the same emulator as the tests (qemu for arm64).
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " rig_emulator)
target_compile_definitions(cli_tests PRIVATE POSABLE_RIG="$<TARGET_FILE:posable-rig>"
  POSABLE_RIG_EMULATOR="${rig_emulator}")
add_dependencies(cli_tests posable-rig)

# rig_compare: whether two posable-rig outputs hold the same rig within tolerances (CI compares
# the arm64 rigs of the sample models with the native ones).
add_executable(rig_compare rig_compare.cpp)
target_link_libraries(rig_compare PRIVATE posable::scene TinyGLTF::TinyGLTF
  nlohmann_json::nlohmann_json posable_warnings)
