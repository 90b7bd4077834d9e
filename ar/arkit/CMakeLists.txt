# posable::ar_arkit: ARKit as a PoseSource. Built by the iOS build only.
add_library(posable_ar_arkit arkit_source.mm)
add_library(posable::ar_arkit ALIAS posable_ar_arkit)
target_include_directories(posable_ar_arkit PUBLIC include)
target_compile_options(posable_ar_arkit PRIVATE -fobjc-arc)
target_link_libraries(posable_ar_arkit PUBLIC posable::ar
  PRIVATE posable_warnings "-framework ARKit" "-framework CoreVideo" "-framework Foundation")
