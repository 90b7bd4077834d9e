#pragma once

#include <functional>

namespace posable::rigging {

/// Reports progress of long work as a fraction in [0, 1]. Called on the thread doing the work;
/// returning false asks the work to stop early (it then returns a result marked cancelled).
using Progress = std::function<bool(double fraction)>;

}  // namespace posable::rigging
