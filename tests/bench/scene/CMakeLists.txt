# scene_io_bench: load and GLB export of every sample model, median milliseconds.
add_executable(scene_io_bench ${CMAKE_CURRENT_SOURCE_DIR}/scene_io_bench.cpp)
target_link_libraries(scene_io_bench PRIVATE posable::scene posable_warnings)
target_compile_definitions(scene_io_bench PRIVATE
  POSABLE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data" POSABLE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
