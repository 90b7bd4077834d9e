# posing_bench: a touch move to an updated joint palette, median microseconds per move.
add_executable(posing_bench ${CMAKE_CURRENT_SOURCE_DIR}/posing_bench.cpp)
target_link_libraries(posing_bench PRIVATE posable::posing posable_warnings)
