#pragma once
// Internal: the Highway targets the morph kernels are built for (included by
// each file that Highway's foreach_target.h compiles once per target, before
// it, so that every kernel is dispatched to the same target).
// SSSE3 adds nothing over SSE4 here, AVX3_DL nothing over AVX3: not built.
// SVE and RVV vectors are sizeless (no members of structs, as
// envelope_simd.cpp's Group's): Arm runs NEON.
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS                                                                       \
    (HWY_SSSE3 | HWY_AVX3_DL | HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128 | HWY_RVV)
#endif
