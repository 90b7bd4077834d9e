#pragma once
// The desktop main loop: a GLFW window with a GL 3.3 core context, Dear ImGui around each frame,
// the mouse as touches and the keyboard as free-camera motion, all forwarded to simulator::App.

#include <simulator/config.h>

namespace posable::platform {

/// Runs the simulator in a window until it is closed (or config.frames frames have been drawn).
/// Returns the process exit code; errors (no display, no GL 3.3) are printed to stderr.
int run_desktop(const simulator::Config& config);

}  // namespace posable::platform
