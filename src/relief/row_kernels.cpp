#include "row_kernels.hpp"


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

__attribute__((target("avx2,fma"))) void relax_avx2(float* u, const float* f,
                                                    const std::uint8_t* d, std::ptrdiff_t s,
                                                    int lo, int hi, int first)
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

} // namespace

void relax_row(float* u, const float* f, const std::uint8_t* d, std::ptrdiff_t s, int lo, int hi,
               int first)
{
    if (has_avx2())
        relax_avx2(u, f, d, s, lo, hi, first);
    else
        relax_baseline(u, f, d, s, lo, hi, first);
}

} // namespace basso::relief::detail
