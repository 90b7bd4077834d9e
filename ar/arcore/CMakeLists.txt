# posable::ar_arcore: ARCore as a PoseSource, and the ARCore session's life (availability, install,
# configuration, pause and resume). It uses the ARCore C API through the target arcore::c_api:
# the Android build defines it as the SDK's header and libarcore_sdk_c.so (an IMPORTED target);
# desktop builds with tests define it as the project's fake API in tests/sdk/arcore, so the same
# sources compile with the project's warnings and are tested on every CI run.
add_library(posable_ar_arcore arcore_source.cpp arcore_session.cpp)
add_library(posable::ar_arcore ALIAS posable_ar_arcore)
target_include_directories(posable_ar_arcore PUBLIC include)
target_link_libraries(posable_ar_arcore PUBLIC posable::ar PRIVATE posable_warnings arcore::c_api)
