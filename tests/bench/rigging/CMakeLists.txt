# rigging_bench: the phases of rigging on the sample models, scaling with mesh size (with peak
# memory), and re-rigging at a new handle count as a slider does. Prints tables of medians.
#   build/<preset>/tests/bench/rigging/rigging_bench [--models] [--scaling] [--slider]
add_executable(rigging_bench rigging_bench.cpp)
target_link_libraries(rigging_bench PRIVATE posable::editor posable::scene posable::rigging
  posable_warnings)
target_compile_definitions(rigging_bench PRIVATE POSABLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
