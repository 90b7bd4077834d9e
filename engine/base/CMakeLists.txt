# posable::base: what every module shares and nothing else: the one result type for expected
# failures, the one atomic file writer, and the restart with glibc's huge-page heap that the
# desktop programs ask for. The C++ standard library and POSIX only, so that every module (rigging
# included) and every platform can use it.
file(GLOB base_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(posable_base ${base_sources})
add_library(posable::base ALIAS posable_base)
target_include_directories(posable_base PUBLIC include PRIVATE src)
target_link_libraries(posable_base PRIVATE posable_warnings)
