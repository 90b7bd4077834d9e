#pragma once
// What the panel tells a person about the rig in words they can act on; the numbers behind it
// go to the log and posable-rig's report. Private to posable::app. Thread-safe: pure functions.

#include <editor/editing_session.h>

#include <string>

namespace posable::app {

/// A sentence or two about the current rig or its failure, or "" when there is nothing to say.
std::string rig_advice(const editor::RigStatus& status);

}  // namespace posable::app
