#pragma once
// Internal: the stack build of RowEnvelopes for up to 16 kernels at once in
// the lanes of AVX-512 registers. The kernels of one source row see the same
// sources in the same order, so the lanes step together; each keeps its own
// stack. The scalar build spends its time in one dependent chain per kernel
// (pop test, crossing, push); here one chain serves 16 kernels.
//
// Exactness: every crossing is the first x where the later source's float
// value f[j] - g[x - xj] is at least the earlier one's, as in the scalar
// build: a ball's closed-form guess is taken as it is when it falls well
// inside a cell (its error is ~1e-4 cell, so no cell changes owner), and is
// otherwise checked against the table at both sides; any other profile is
// decided by a binary search on the table.
#include "envelope.hpp"

#include <cstdint>

namespace basso::morph::detail {

constexpr int simd_lanes = 16;

/// True when the processor runs the AVX-512 code and it is allowed.
bool simd_build_available() noexcept;
/// Allows or forbids the AVX-512 code (default: allowed), so that tests
/// can run the scalar build and sweep on any processor. Not thread-safe
/// against running transforms.
void set_simd_allowed(bool allowed) noexcept;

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

/// Builds every lane, 16 at a time: entry t of lane a at source/start[a *
/// capacity + t] (as the scalar build), count[a] entries.
void simd_build(const SimdBuild& in, int capacity, int* source, int* start, int* count);

/// One lane's envelope written to its targets (RowEnvelopes::sweep), 16
/// cells at a time: entries [0, count) of source/start, cells [x_begin,
/// x_end) with start[0] <= x_begin.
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

} // namespace basso::morph::detail
