# posable::ar_arkit_frames: ARKit's frame data as plain structs and their conversion to the
# project's frames. No Apple headers: built and tested on every platform.
add_library(posable_ar_arkit_frames arkit_frames.cpp)
add_library(posable::ar_arkit_frames ALIAS posable_ar_arkit_frames)
target_include_directories(posable_ar_arkit_frames PUBLIC include)
target_link_libraries(posable_ar_arkit_frames PUBLIC posable::ar PRIVATE posable_warnings)

# posable::ar_arkit: ARKit as a PoseSource, the Objective-C++ file that reads ARFrame into those
# structs. Built by the iOS build only.
if(IOS)
  add_library(posable_ar_arkit arkit_source.mm)
  add_library(posable::ar_arkit ALIAS posable_ar_arkit)
  target_include_directories(posable_ar_arkit PUBLIC include)
  target_compile_options(posable_ar_arkit PRIVATE -fobjc-arc)
  target_link_libraries(posable_ar_arkit PUBLIC posable::ar_arkit_frames
    PRIVATE posable_warnings "-framework ARKit" "-framework CoreVideo" "-framework Foundation")
endif()
