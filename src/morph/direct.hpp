#pragma once
// Internal: the row transform of envelope.hpp computed directly, 2w + 1
// taps a cell, for the narrow kernels where that beats the envelope's stack.
//
//   v(x) = max_{|k| <= w} f[x - shift - k] - g[k],  raised into the targets
//
// The envelope spends a dependent chain of gathers on each source (pop
// test, crossing, push); here every tap is a contiguous load, a subtraction
// and a max over a vector of cells, which on a CPU with slow gathers (AVX2)
// is several times cheaper for the kernels of tools up to 100 cells in
// radius (w up to direct_max_w()). The value is the float maximum of the very
// expressions a brute-force loop compares, and among equal values the
// source of largest index is named (as the envelope does): the SIMD code
// (direct_simd.cpp, every Highway target) and the scalar code give the same
// targets bit for bit.
#include "envelope.hpp"

#include <cstdint>

namespace basso::morph::detail {

/// Kernels up to this half-width (cells) are computed directly: 100 unless a
/// test changed it (basso/morph/testing.hpp). Measured with AVX2
/// (`BASSO_SIMD=avx2 OMP_NUM_THREADS=1 morph_bench`, machinable, 2026-12-18):
/// direct everywhere up to 100 is faster than any lower limit at every
/// radius from 5 to 100 cells (R = 5: 0.20 -> 0.04 s, R = 50: 1.08 -> 0.49
/// s, R = 100: 1.59 -> 1.34 s); its cost grows with w, the envelope's does
/// not, so wider kernels keep the envelope.
int direct_max_w() noexcept;
constexpr int default_direct_max_w = 100;

/// One lane's transform. `f` holds the sources j in [j_lo, j_lo + f_count)
/// with -inf where there is no material (NaN replaced), readable
/// direct_padding entries beyond; it covers every source a cell of [x_begin,
/// x_end) reaches.
struct DirectRow {
    const float* f = nullptr;
    int j_lo = 0;
    int shift = 0;
    const float* g = nullptr; // g[-w..w]
    int w = 0;
    int x_begin = 0, x_end = 0;
    RowTarget first, second; // second.value null: none
    int source_base = 0;
    const std::uint8_t* live = nullptr; // as Lane::live
    int live_origin = 0, live_chunks = 0;
};

/// Entries past the sources that the SIMD code may read (one vector).
constexpr int direct_padding = 64;

/// Raises the lane's targets: SIMD when simd_lanes() > 0, scalar otherwise.
void direct_row(const DirectRow& row);
/// The SIMD code of the target chosen (envelope_simd.hpp's selection).
void simd_direct(const DirectRow& row);

/// False when no cell of chunks c0..c1 (clamped to the lane's chunks) is live.
bool any_live(const DirectRow& row, int x0, int x1) noexcept;

} // namespace basso::morph::detail
