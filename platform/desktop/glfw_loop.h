#pragma once
// The desktop main loop: a GLFW window with a GL 3.3 core context, files dropped on it opened,
// the mouse as touches and the keyboard as free-camera motion, all forwarded to the app core
// through simulator::Desktop.

#include <simulator/config.h>

namespace posable::platform {

/// Runs the simulator in a window until it is closed (or config.frames frames have been drawn).
/// Returns the process exit code; errors (no display, no GL 3.3) are printed to stderr.
int run_desktop(const simulator::Config& config);

}  // namespace posable::platform
