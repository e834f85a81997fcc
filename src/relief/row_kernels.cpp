#include "row_kernels.hpp"

#include "basso/relief/testing.hpp"

#include <atomic>

namespace basso::relief::detail {

namespace {

// 1/diag with 1/0 := 0, so one update keeps non-unknowns at 0.
constexpr float inverse_diag[5] = {0.0f, 1.0f, 0.5f, 1.0f / 3.0f, 0.25f};

// Only the cells of this colour, every second column. (GCC 12 does not
// vectorise the full-row blend form of this loop, not even for AVX2: it sees
// control flow. Touching half the cells halves the scalar work.)
__attribute__((always_inline)) inline void relax_body(float* u, const float* f,
                                                      const std::uint8_t* d, std::ptrdiff_t s,
                                                      int lo, int hi, int first)
{
    for (int c = lo + ((lo ^ first) & 1); c < hi; c += 2)
        u[c] = (f[c] + u[c - 1] + u[c + 1] + u[c - s] + u[c + s]) * inverse_diag[d[c]];
}

__attribute__((target("avx2,fma"))) void relax_avx2(float* u, const float* f, const std::uint8_t* d,
                                                    std::ptrdiff_t s, int lo, int hi, int first)
{
    relax_body(u, f, d, s, lo, hi, first);
}

void relax_baseline(float* u, const float* f, const std::uint8_t* d, std::ptrdiff_t s, int lo,
                    int hi, int first)
{
    relax_body(u, f, d, s, lo, hi, first);
}

bool has_avx2()
{
    static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return yes;
}

std::atomic<bool> g_avx2_allowed{true};
std::atomic<bool> g_ran[4] = {false, false, false, false}; // by Kernel

} // namespace

bool use_avx2() noexcept
{
    return has_avx2() && g_avx2_allowed.load(std::memory_order_relaxed);
}

void note_kernel_ran(Kernel kernel) noexcept
{
    // Written once per reset only, so the threads do not fight over the line.
    std::atomic<bool>& ran = g_ran[static_cast<int>(kernel)];
    if (!ran.load(std::memory_order_relaxed))
        ran.store(true, std::memory_order_relaxed);
}

void relax_row(float* u, const float* f, const std::uint8_t* d, std::ptrdiff_t s, int lo, int hi,
               int first)
{
    if (use_avx2()) {
        note_kernel_ran(Kernel::relax_avx2);
        relax_avx2(u, f, d, s, lo, hi, first);
    } else {
        note_kernel_ran(Kernel::relax_baseline);
        relax_baseline(u, f, d, s, lo, hi, first);
    }
}

} // namespace basso::relief::detail

namespace basso::relief::testing {

bool cpu_has_avx2_fma() noexcept
{
    return detail::has_avx2();
}

void allow_avx2_fma(bool allowed) noexcept
{
    detail::g_avx2_allowed.store(allowed, std::memory_order_relaxed);
}

KernelRuns kernel_runs() noexcept
{
    const auto ran = [](detail::Kernel k) {
        return detail::g_ran[static_cast<int>(k)].load(std::memory_order_relaxed);
    };
    return {ran(detail::Kernel::blur_avx2), ran(detail::Kernel::blur_baseline),
            ran(detail::Kernel::relax_avx2), ran(detail::Kernel::relax_baseline)};
}

void reset_kernel_runs() noexcept
{
    for (std::atomic<bool>& ran : detail::g_ran)
        ran.store(false, std::memory_order_relaxed);
}

} // namespace basso::relief::testing
