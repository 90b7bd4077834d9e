#pragma once
// Expected failures in the AR module (unreadable session, missing video frame, bad calibration)
// come back as values carrying a message a person can act on; no exception leaves the module.
// The types are the project's one result type (base/result.h); these names keep ar's code short.

#include <base/result.h>

namespace posable::ar {

using Status = posable::Status;
template <class T>
using Result = posable::Result<T>;

}  // namespace posable::ar
