// Included ahead of every C++ source on Arm (see the top-level CMakeLists.txt): the NEON
// intrinsics are declared with the target's fused multiply-add, as clang's arm_neon.h needs, and
// the feature macro is then taken away, so that Eigen (and Embree's SSE emulation) choose their
// separate multiply and add, as on x86-64.
#pragma once
#include <arm_neon.h>
#undef __ARM_FEATURE_FMA
