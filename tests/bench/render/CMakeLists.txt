# render_bench: CPU cost of a frame's palette update and draw submission (100 and 1,000 joints),
# and a 100k-vertex skinned draw against the same mesh unskinned. Run by hand:
#   xvfb-run -a build/<dir>/tests/bench/render/render_bench
add_executable(render_bench ${CMAKE_CURRENT_SOURCE_DIR}/render_bench.cpp)
target_link_libraries(render_bench PRIVATE posable::render posable::scene posable_warnings)
