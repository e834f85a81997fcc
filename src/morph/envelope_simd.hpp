#pragma once
// Internal: the stack build and the sweep of RowEnvelopes in SIMD registers,
// written once with Google Highway and compiled for every target it has
// (x86: SSE4, AVX2, AVX-512; Arm: NEON, SVE), the best one the processor
// runs chosen at run time. One lane per kernel: the kernels of one source
// row see the same sources in the same order, so the lanes step together;
// each keeps its own stack. The scalar build spends its time in one
// dependent chain per kernel (pop test, crossing, push); here one chain
// serves a whole group of kernels (8 on AVX2, 16 on AVX-512).
//
// Exactness: the same float expressions and comparisons as the scalar build
// (envelope.cpp), step for step: every crossing is the first x where the
// later source's float value f[j] - g[x - xj] is at least the earlier one's;
// a ball's closed-form guess is taken as it is when it falls well inside a
// cell and is otherwise checked against the table at both sides and, when
// wrong, corrected by the same binary search; any other profile is decided
// by a binary search on the table. The output equals the scalar build's bit
// for bit.
//
// The code in use: environment variable BASSO_SIMD (read once, at the first
// transform): "scalar" (the scalar build and sweep), a Highway target name
// ("sse4", "avx2", "avx3" or "avx512", "neon", "sve", ...; ignored when the
// processor lacks it) or "best" (the default). Tests switch it with
// basso/morph/testing.hpp.
#include "envelope.hpp"

#include <cstdint>

namespace basso::morph::detail {

/// Kernels per SIMD group of the code in use (the vector's float lanes);
/// 0: the scalar build and sweep run.
int simd_lanes() noexcept;
inline bool simd_build_available() noexcept
{
    return simd_lanes() > 0;
}

/// Extra entries past each lane's stack (and after the last lane) the SIMD
/// build and sweep need: the stacks of lane a start at a * capacity with
/// capacity at least one more than the most sources a lane can push, and
/// the arrays are simd_padding entries longer than lanes * capacity, with
/// the lane count rounded up to whole groups.
constexpr int simd_padding = 64;

/// Input of one build: the lanes' kernels live in one table (`table`: every
/// kernel's g points into it, within 2^31 floats), j_begin/j_end give each
/// lane's sources; skip flags as in Lane.
struct SimdBuild {
    const float* f = nullptr;
    int shift = 0;
    const Lane* lanes = nullptr;
    int lane_count = 0;
    const int* j_begin = nullptr;
    const int* j_end = nullptr;
    const float* table = nullptr;
    bool arc = false;
};

/// Builds every lane, simd_lanes() at a time: entry t of lane a at
/// source/start[a * capacity + t] (as the scalar build), count[a] entries.
void simd_build(const SimdBuild& in, int capacity, int* source, int* start, int* count);

/// One lane's envelope written to its targets (RowEnvelopes::sweep), a
/// vector of cells at a time: entries [0, count) of source/start (readable
/// simd_padding entries further), cells [x_begin, x_end) with start[0] <=
/// x_begin.
struct SimdSweep {
    const float* f = nullptr;
    const float* g = nullptr; // g[-w..w]
    int w = 0, shift = 0;
    const int* source = nullptr;
    const int* start = nullptr;
    int count = 0, x_begin = 0, x_end = 0;
    RowTarget first, second; // second.value null: none
    int source_base = 0;
    const std::uint8_t* live = nullptr; // as Lane::live
    int live_origin = 0, live_chunks = 0;
};
void simd_sweep(const SimdSweep& in);

/// Records that the SIMD code of `target` (a Highway target bit) ran.
void note_simd_ran(std::int64_t target) noexcept;

} // namespace basso::morph::detail
