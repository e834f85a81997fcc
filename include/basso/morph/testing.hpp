#pragma once
/// For tests only: which envelope code the dilation (cl_surface, opening,
/// machinable) runs. The row envelopes have a scalar build and sweep and an
/// AVX-512 one, chosen at run time; these hooks let a test force the scalar
/// code on any processor and check that the AVX-512 code really ran where the
/// processor has it. Not thread-safe against transforms running meanwhile.
namespace basso::morph::testing {

/// True when this processor has every AVX-512 subset the envelope code uses
/// (F, DQ, BW, VL, VPOPCNTDQ), whether or not it is allowed.
bool cpu_has_avx512() noexcept;

/// Allows (the default) or forbids the AVX-512 envelope code.
void allow_avx512(bool allowed) noexcept;

/// True when the AVX-512 envelope code (build or sweep) ran since the last
/// reset_avx512_ran().
bool avx512_ran() noexcept;
void reset_avx512_ran() noexcept;

} // namespace basso::morph::testing
