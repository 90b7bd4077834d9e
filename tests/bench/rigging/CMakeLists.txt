# rigging_bench: the phases of rigging on the sample models, scaling with mesh size (with peak
# memory), re-rigging at a new handle count as a slider does, and posable-rig end to end on mesh
# files given as arguments (against Blender's automatic weights where blender is installed).
# Prints tables of medians.
#   build/<preset>/tests/bench/rigging/rigging_bench [--models] [--scaling] [--slider]
#       [--repeats N] [MESH...]
add_executable(rigging_bench rigging_bench.cpp)
target_link_libraries(rigging_bench PRIVATE posable::base posable::editor posable::scene
  posable::rigging nlohmann_json::nlohmann_json posable_warnings)
target_compile_definitions(rigging_bench PRIVATE POSABLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  POSABLE_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}" POSABLE_RIG="$<TARGET_FILE:posable-rig>")
add_dependencies(rigging_bench posable-rig)

# rig_quality_bench: tips with a bone of their own, fallback share, weight mass dropped by the
# influence limit, stray islands of joints' regions and handle stability, per model and handle
# count (the creatures of the rigging tests, the sample models, and mesh files given as arguments).
#   build/<preset>/tests/bench/rigging/rig_quality_bench [--tips] [--weights] [--stability]
#       [--influences] [--regions] [--find-tips] [--explain-regions MODEL N] [MESH...]
add_executable(rig_quality_bench rig_quality_bench.cpp
  ${PROJECT_SOURCE_DIR}/tests/rigging/creatures.cpp ${PROJECT_SOURCE_DIR}/tests/rigging/shapes.cpp
  ${PROJECT_SOURCE_DIR}/tests/rigging/rig_quality.cpp)
target_include_directories(rig_quality_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/rigging)
target_link_libraries(rig_quality_bench PRIVATE posable::scene posable::rigging posable_warnings)
target_compile_definitions(rig_quality_bench PRIVATE POSABLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
