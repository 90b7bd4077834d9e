// The OFF reader, through load_model as the app and posable-rig call it.

#include "fuzz_target.h"

POSABLE_FUZZ_TARGET(off) { return posable::fuzz::load_as(data, size, ".off"); }
