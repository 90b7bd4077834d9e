# platform/: window, GL context and input per OS (filled in with the simulator work).
