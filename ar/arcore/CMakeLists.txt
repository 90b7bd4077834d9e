# posable::ar_arcore: ARCore as a PoseSource. Built by the Android build only; the app provides
# the ARCore SDK's include folder and library as ARCORE_INCLUDE_DIR and ARCORE_LIBRARY.
add_library(posable_ar_arcore arcore_source.cpp)
add_library(posable::ar_arcore ALIAS posable_ar_arcore)
target_include_directories(posable_ar_arcore PUBLIC include PRIVATE ${ARCORE_INCLUDE_DIR})
target_link_libraries(posable_ar_arcore PUBLIC posable::ar PRIVATE posable_warnings ${ARCORE_LIBRARY})
