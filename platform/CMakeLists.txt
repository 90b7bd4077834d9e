# platform/: window, GL context, main loop and input per OS. Only this folder knows the OS; it
# forwards to the app's entry points (app/simulator/include/simulator/app.h). See README.md.
if(POSABLE_DESKTOP AND NOT ANDROID AND NOT IOS)
  add_subdirectory(desktop)
endif()
