# The fake ARCore C API (include/arcore_c_api.h, written from Google's public reference), driven
# by recorded frames (fake_arcore.h). It stands for the SDK as arcore::c_api, which
# posable::ar_arcore uses.
add_library(posable_fake_arcore STATIC fake_arcore.cpp)
target_include_directories(posable_fake_arcore PUBLIC include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(posable_fake_arcore PUBLIC glm::glm PRIVATE posable_warnings)
add_library(arcore::c_api ALIAS posable_fake_arcore)
