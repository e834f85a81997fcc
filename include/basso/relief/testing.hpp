#pragma once
/// For tests only: which code the relief's run-time-dispatched row kernels
/// run. The masked blur's weighted sums (masked_blur, unsharp_mask) and the
/// Poisson solver's smoother rows are compiled for AVX2 + FMA and for the
/// x86-64 baseline and chosen at run time; these hooks let a test force the
/// baseline on any processor and check which code really ran. Not
/// thread-safe against filters or solves running meanwhile.
namespace basso::relief::testing {

/// True when this processor has AVX2 and FMA, whether or not they are allowed.
bool cpu_has_avx2_fma() noexcept;

/// Allows (the default) or forbids the AVX2 + FMA kernels.
void allow_avx2_fma(bool allowed) noexcept;

/// Which kernels ran since the last reset_kernel_runs().
struct KernelRuns {
    bool blur_avx2 = false;      ///< the blur's weighted sum, AVX2 + FMA
    bool blur_baseline = false;  ///< ... baseline (SSE2)
    bool relax_avx2 = false;     ///< the smoother's row relaxation, AVX2 + FMA
    bool relax_baseline = false; ///< ... baseline
};
KernelRuns kernel_runs() noexcept;
void reset_kernel_runs() noexcept;

} // namespace basso::relief::testing
