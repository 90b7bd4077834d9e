# platform/: window, GL context, main loop and input per OS. Only this folder knows the OS; it
# forwards to the app core's entry points (app/core/include/app/app.h). See README.md.
#
# mobile/ is what both phone shells share that needs no OS: built for the phones and, with the
# tests, on the desktop, where tests/mobile runs it.
if(TARGET posable::app AND (ANDROID OR IOS OR POSABLE_TESTS))
  add_subdirectory(mobile)
endif()
if(ANDROID OR (TARGET posable::ar_arcore AND TARGET posable::mobile))
  add_subdirectory(android)
endif()
if(IOS)
  add_subdirectory(ios)
elseif(POSABLE_DESKTOP AND NOT ANDROID)
  add_subdirectory(desktop)
endif()
