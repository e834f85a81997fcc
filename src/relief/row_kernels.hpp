#pragma once
// Internal: the innermost row loops of the multigrid smoother, compiled for
// AVX2 + FMA as well as the baseline and chosen at run time (the build targets
// plain x86-64; a virtual CPU may hide some x86-64-v3 features, so AVX2 and
// FMA are asked for by name).
#include <cstddef>
#include <cstdint>

namespace basso::relief::detail {

/// One red-black Gauss-Seidel half-sweep on columns [lo, hi) of a padded row:
/// cells with (c & 1) == first and d != 0 get (f + sum of the 4 neighbours) / d,
/// the others keep their value. u points at column 0 of the row, s = stride.
/// True when the AVX2 + FMA kernels are to run: the processor has both and
/// testing::allow_avx2_fma has not forbidden them.
bool use_avx2() noexcept;

/// Records that a dispatched kernel ran (testing::kernel_runs).
enum class Kernel { blur_avx2, blur_baseline, relax_avx2, relax_baseline };
void note_kernel_ran(Kernel kernel) noexcept;

void relax_row(float* u, const float* f, const std::uint8_t* d, std::ptrdiff_t s, int lo, int hi,
               int first);

} // namespace basso::relief::detail
