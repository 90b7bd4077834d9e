# ar_bench: replay decode to upload-ready frames (1080p) and marker tracking (720p) on one core.
if(TARGET posable_ar_testkit AND NOT TARGET ar_bench)
  add_executable(ar_bench ${CMAKE_CURRENT_SOURCE_DIR}/ar_bench.cpp)
  target_link_libraries(ar_bench PRIVATE posable_ar_testkit posable_warnings)
  target_compile_definitions(ar_bench PRIVATE POSABLE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
endif()
