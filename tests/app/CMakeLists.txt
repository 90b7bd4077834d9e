# The app core driven as a platform drives it, headless through EGL, with a camera of the tests'
# own (neither a replay nor a marker board).
posable_add_test(app_tests SOURCES app_test.cpp panel_test.cpp command_test.cpp advice_test.cpp
  free_view_test.cpp
  LIBS posable::app)
# advice_test and free_view_test check private helpers of the core.
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/core/src)
