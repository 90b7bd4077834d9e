# The desktop simulator `posable`: a GLFW window with a GL 3.3 core context (the app core draws its
# own panel through the renderer), or headless through EGL (no window) for tests and benchmarks.
find_package(glfw3 3.3 REQUIRED)

add_executable(posable main.cpp glfw_loop.cpp)
target_link_libraries(posable PRIVATE posable::base posable::simulator glfw posable_warnings)
