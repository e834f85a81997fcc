#pragma once
/// For tests and benchmarks: which envelope code the dilation (cl_surface,
/// opening, machinable) runs. The row envelopes have a scalar build and sweep
/// and a SIMD one (Google Highway) compiled for several targets, the best
/// one the processor runs chosen at run time (or the one the environment
/// variable BASSO_SIMD names: "scalar", "best", or a target name such as
/// "avx2", "avx512", "neon"). These hooks let a test run each code on any
/// processor and check that the code it asked for really ran. Not
/// thread-safe against transforms running meanwhile.
#include <string>
#include <vector>

namespace basso::morph::testing {

/// A SIMD target the envelope code is compiled for.
struct SimdTarget {
    std::string name; ///< Highway's name, lower case: "avx3" (AVX-512), "avx2", "sse4", "neon", ...
    bool available;   ///< this processor runs it
};

/// Every SIMD target compiled in, best first.
std::vector<SimdTarget> simd_targets();

/// Selects the envelope code: "scalar", "best" (the best target the
/// processor runs) or a target name ("avx512" is "avx3"). False (and
/// nothing changed) for an unknown name or a target the processor lacks.
bool use_envelope_code(const std::string& name);

/// The envelope code in use now: "scalar" or a target name.
std::string envelope_code();

/// The SIMD targets whose code (build or sweep) ran since the last
/// reset_simd_ran(), "+"-separated ("" when only scalar code ran).
std::string simd_ran();
void reset_simd_ran() noexcept;

/// Row kernels up to this half-width (cells) skip the envelopes and are
/// computed directly, 2w + 1 taps a cell (default 100): 0 runs every kernel
/// through the envelopes, a large value every kernel directly. Returns the
/// previous value.
int set_direct_max_w(int half_width) noexcept;

} // namespace basso::morph::testing
