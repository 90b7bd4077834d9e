# The app core driven as a platform drives it, headless through EGL, with a camera of the tests'
# own (neither a replay nor a marker board).
posable_add_test(app_tests SOURCES app_test.cpp panel_test.cpp command_test.cpp
  LIBS posable::app)
