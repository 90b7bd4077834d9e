#pragma once
// The registered targets, for the regression test.

#include <map>
#include <string>

#include "fuzz_target.h"

namespace posable::fuzz {

std::map<std::string, Target>& registry();

}  // namespace posable::fuzz
