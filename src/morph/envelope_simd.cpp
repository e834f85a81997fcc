#include "envelope_simd.hpp"

#include "basso/morph/testing.hpp"

#include <immintrin.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>

// GCC 12 warns about the undefined source operand inside its own intrinsics.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#define BASSO_AVX512 __attribute__((target("avx512f,avx512vl,avx512dq,avx512bw,avx512vpopcntdq")))
#define BASSO_AVX512_INLINE BASSO_AVX512 __attribute__((always_inline)) inline

namespace basso::morph::detail {

namespace {
std::atomic<bool> g_simd_allowed{true};
std::atomic<bool> g_simd_ran{false}; // for testing::avx512_ran

bool cpu_has_simd() noexcept
{
    static const bool available =
        __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
        __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx512vpopcntdq");
    return available;
}

// Written once per reset only, so the threads do not fight over the line.
void note_simd_ran() noexcept
{
    if (!g_simd_ran.load(std::memory_order_relaxed))
        g_simd_ran.store(true, std::memory_order_relaxed);
}
} // namespace

void set_simd_allowed(bool allowed) noexcept
{
    g_simd_allowed.store(allowed, std::memory_order_relaxed);
}

bool simd_build_available() noexcept
{
    return g_simd_allowed.load(std::memory_order_relaxed) && cpu_has_simd();
}

namespace {

/// One group of up to 16 lanes: per-lane kernel constants and the tops of
/// the stacks (source, start, value), kept in registers.
struct Group {
    __m512i w, g0;  // half-width; index of g[0] in the shared table
    __m512 rho2;    // ball: rho^2 in cells^2
    __m512i top;    // stack top index (-1: empty)
    __m512i ti, tz; // top source index, where it starts to win
    __m512 tf;      // f at the top source
    __m512i slot;   // where the lane's stack begins: lane number * capacity
};

/// The pair of one crossing: the later source j (same in every lane) and the
/// earlier source i (each lane's stack top).
struct Pair {
    __m512i xj, xi, g0;
    __m512 fj, fi;
};

/// Lanes of m where j is at least as high as i at x (x valid for both).
BASSO_AVX512_INLINE __mmask16 wins(const float* table, const Pair& p, __m512i x, __mmask16 m)
{
    const __m512 zero = _mm512_setzero_ps();
    const __m512i at_j = _mm512_add_epi32(p.g0, _mm512_sub_epi32(x, p.xj));
    const __m512i at_i = _mm512_add_epi32(p.g0, _mm512_sub_epi32(x, p.xi));
    const __m512 gj = _mm512_mask_i32gather_ps(zero, m, at_j, table, 4);
    const __m512 gi = _mm512_mask_i32gather_ps(zero, m, at_i, table, 4);
    return _mm512_mask_cmp_ps_mask(m, _mm512_sub_ps(p.fj, gj), _mm512_sub_ps(p.fi, gi), _CMP_GE_OQ);
}

/// First x in [lo, hi) where j wins, or hi, in the lanes of m (monotone predicate).
BASSO_AVX512_INLINE __m512i search(const float* table, const Pair& p, __m512i lo, __m512i hi,
                                   __mmask16 m)
{
    const __m512i one = _mm512_set1_epi32(1);
    for (;;) {
        const __mmask16 open = _mm512_mask_cmplt_epi32_mask(m, lo, hi);
        if (!open)
            return lo;
        const __m512i mid = _mm512_srai_epi32(_mm512_add_epi32(lo, hi), 1);
        const __mmask16 yes = wins(table, p, mid, open);
        hi = _mm512_mask_mov_epi32(hi, yes, mid);
        lo = _mm512_mask_mov_epi32(lo, open & ~yes, _mm512_add_epi32(mid, one));
    }
}

/// The ball's closed-form switch point (see arc_crossing in envelope.cpp),
/// clamped to [lo, hi]; checked by the caller.
BASSO_AVX512_INLINE __m512i arc_guess(const Pair& p, __m512 rho2, float inv_pixel, __m512i lo,
                                      __m512i hi, __mmask16& trusted)
{
    const __m512 da = _mm512_mul_ps(_mm512_sub_ps(p.fj, p.fi), _mm512_set1_ps(inv_pixel));
    const __m512 dx = _mm512_cvtepi32_ps(_mm512_sub_epi32(p.xj, p.xi));
    const __m512 length2 = _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(da, da));
    const __m512 quarter = _mm512_set1_ps(0.25f);
    const __m512 room = _mm512_sub_ps(rho2, _mm512_mul_ps(quarter, length2));
    const __m512 lhs = _mm512_mul_ps(room, _mm512_mul_ps(dx, dx));
    const __m512 rhs = _mm512_mul_ps(_mm512_mul_ps(quarter, _mm512_mul_ps(da, da)), length2);
    const __mmask16 none = _mm512_cmp_ps_mask(room, _mm512_setzero_ps(), _CMP_LT_OQ) |
                           _mm512_cmp_ps_mask(lhs, rhs, _CMP_LT_OQ);
    const __m512 half_sum =
        _mm512_mul_ps(_mm512_set1_ps(0.5f), _mm512_cvtepi32_ps(_mm512_add_epi32(p.xi, p.xj)));
    const __m512 root =
        _mm512_sqrt_ps(_mm512_div_ps(_mm512_max_ps(room, _mm512_setzero_ps()), length2));
    const __m512 xc = _mm512_sub_ps(half_sum, _mm512_mul_ps(da, root));
    // floor(xc) + 1, saturated to the clamp range first so the conversion is safe.
    const __m512 lo_f = _mm512_cvtepi32_ps(lo);
    const __m512 hi_f = _mm512_cvtepi32_ps(hi);
    const __m512 clamped =
        _mm512_min_ps(_mm512_max_ps(xc, _mm512_sub_ps(lo_f, _mm512_set1_ps(1.0f))), hi_f);
    const __m512i floor_xc =
        _mm512_cvt_roundps_epi32(clamped, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    // As arc_crossing: a switch point well inside a cell (its error is
    // ~1e-4 cell) needs no check against the table.
    const __m512 fraction =
        _mm512_sub_ps(xc, _mm512_roundscale_ps(xc, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
    const __mmask16 inside = _mm512_cmp_ps_mask(fraction, _mm512_set1_ps(0.01f), _CMP_GT_OQ) &
                             _mm512_cmp_ps_mask(fraction, _mm512_set1_ps(0.99f), _CMP_LT_OQ);
    __m512i s = _mm512_add_epi32(floor_xc, _mm512_set1_epi32(1));
    s = _mm512_min_epi32(_mm512_max_epi32(s, lo), hi);
    // No crossing of the upper halves: the higher source wins throughout.
    const __mmask16 higher = _mm512_cmp_ps_mask(da, _mm512_setzero_ps(), _CMP_GT_OQ);
    s = _mm512_mask_mov_epi32(s, none & higher, lo);
    s = _mm512_mask_mov_epi32(s, none & ~higher, hi);
    trusted = inside & ~none;
    return s;
}

/// The switch points of the lanes in m: first x in [lo, hi) where j wins, or hi.
BASSO_AVX512_INLINE __m512i crossing(const float* table, const Pair& p, const Group& group,
                                     bool arc, float inv_pixel, __m512i lo, __m512i hi, __mmask16 m)
{
    const __m512i one = _mm512_set1_epi32(1);
    if (!arc) {
        // Cheap ends first, as general_crossing: flat profiles and sources far
        // above or below the other settle here.
        const __mmask16 at_lo = wins(table, p, lo, m);
        const __m512i last = _mm512_sub_epi32(hi, one);
        const __mmask16 inner = wins(table, p, last, m & ~at_lo);
        __m512i s = _mm512_mask_mov_epi32(hi, at_lo, lo);
        if (inner)
            s = _mm512_mask_mov_epi32(s, inner,
                                      search(table, p, _mm512_add_epi32(lo, one), last, inner));
        return s;
    }
    __mmask16 trusted = 0;
    const __m512i s = arc_guess(p, group.rho2, inv_pixel, lo, hi, trusted);
    m &= ~trusted;
    if (!m)
        return s;
    const __m512i before = _mm512_sub_epi32(s, one);
    // Wrong when j already wins one cell earlier, or not yet at s.
    const __mmask16 early = wins(table, p, before, _mm512_mask_cmpgt_epi32_mask(m, s, lo));
    const __mmask16 can_check = _mm512_mask_cmplt_epi32_mask(m, s, hi);
    const __mmask16 late = can_check & ~wins(table, p, s, can_check & ~early);
    const __mmask16 wrong = early | (late & ~early);
    if (!wrong)
        return s;
    // Early: the answer is in [lo, s - 1] (s - 1 when nothing earlier wins);
    // late: in [s + 1, hi].
    const __m512i search_lo = _mm512_mask_mov_epi32(_mm512_add_epi32(s, one), early, lo);
    const __m512i search_hi = _mm512_mask_mov_epi32(hi, early, before);
    return _mm512_mask_mov_epi32(s, wrong, search(table, p, search_lo, search_hi, wrong));
}

struct GroupIo {
    const SimdBuild* in;
    int first_lane, lanes, capacity;
    int* source;
    int* start;
    const std::uint16_t* skip_bits; // per source block: lanes to skip
    float inv_pixel;
};

BASSO_AVX512 void build_group(const GroupIo& io, int* count)
{
    const SimdBuild& in = *io.in;
    const float* f = in.f;
    const float* table = in.table;
    alignas(64) int w[simd_lanes] = {}, g0[simd_lanes] = {}, jb[simd_lanes] = {},
                    je[simd_lanes] = {};
    alignas(64) float rho2[simd_lanes] = {};
    int j_lo = std::numeric_limits<int>::max(), j_hi = std::numeric_limits<int>::min();
    for (int a = 0; a < io.lanes; ++a) {
        const RowKernel& kernel = *in.lanes[io.first_lane + a].kernel;
        w[a] = kernel.w;
        g0[a] = static_cast<int>(kernel.g - table);
        rho2[a] = kernel.rho2;
        jb[a] = in.j_begin[io.first_lane + a];
        je[a] = in.j_end[io.first_lane + a];
        j_lo = std::min(j_lo, jb[a]);
        j_hi = std::max(j_hi, je[a]);
    }
    Group group;
    group.w = _mm512_load_si512(w);
    group.g0 = _mm512_load_si512(g0);
    group.rho2 = _mm512_load_ps(rho2);
    group.top = _mm512_set1_epi32(-1);
    group.ti = group.tz = _mm512_setzero_si512();
    group.tf = _mm512_setzero_ps();
    group.slot =
        _mm512_mullo_epi32(_mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
                           _mm512_set1_epi32(io.capacity));
    const __m512i jb_v = _mm512_load_si512(jb);
    const __m512i je_v = _mm512_load_si512(je);
    const __m512i shift = _mm512_set1_epi32(in.shift);
    const __m512i one = _mm512_set1_epi32(1);
    const __m512i minus_one = _mm512_set1_epi32(-1);
    const __mmask16 live = static_cast<__mmask16>((1u << io.lanes) - 1u);
    int* source = io.source;
    int* start = io.start;
    for (int j = j_lo; j < j_hi; ++j) {
        const float fj = f[j];
        if (!(fj > -std::numeric_limits<float>::infinity()))
            continue; // no material: -inf (or NaN)
        const __m512i jv = _mm512_set1_epi32(j);
        __mmask16 act =
            live & _mm512_cmpge_epi32_mask(jv, jb_v) & _mm512_cmplt_epi32_mask(jv, je_v);
        if (io.skip_bits)
            act &= static_cast<__mmask16>(~io.skip_bits[j / prune_block]);
        if (!act)
            continue;
        Pair p;
        p.xj = _mm512_set1_epi32(j + in.shift);
        p.fj = _mm512_set1_ps(fj);
        p.g0 = group.g0;
        const __m512i left = _mm512_sub_epi32(p.xj, group.w); // j's first cell
        // Pop every top that j beats where that top starts to win.
        __mmask16 pending = _mm512_mask_cmpge_epi32_mask(act, group.top, _mm512_setzero_si512());
        __mmask16 stopped = 0;
        while (pending) {
            p.xi = _mm512_add_epi32(group.ti, shift);
            p.fi = group.tf;
            const __mmask16 reach = _mm512_mask_cmpge_epi32_mask(pending, group.tz, left);
            const __mmask16 pop = wins(table, p, group.tz, reach);
            stopped |= pending & ~pop;
            if (!pop)
                break;
            group.top = _mm512_mask_sub_epi32(group.top, pop, group.top, one);
            pending = _mm512_mask_cmpge_epi32_mask(pop, group.top, _mm512_setzero_si512());
            const __m512i at = _mm512_add_epi32(group.top, group.slot);
            group.ti = _mm512_mask_i32gather_epi32(group.ti, pending, at, source, 4);
            group.tz = _mm512_mask_i32gather_epi32(group.tz, pending, at, start, 4);
            group.tf = _mm512_mask_i32gather_ps(group.tf, pending, group.ti, f, 4);
        }
        __m512i s = left; // an empty stack: j wins from its first cell
        if (stopped) {
            p.xi = _mm512_add_epi32(group.ti, shift);
            p.fi = group.tf;
            const __m512i lo = _mm512_max_epi32(_mm512_add_epi32(group.tz, one), left);
            const __m512i hi = _mm512_add_epi32(_mm512_add_epi32(p.xi, group.w), one);
            const __mmask16 gap = _mm512_mask_cmpge_epi32_mask(stopped, lo, hi);
            s = _mm512_mask_mov_epi32(s, gap, lo);
            const __mmask16 need = stopped & ~gap;
            if (need)
                s = _mm512_mask_mov_epi32(
                    s, need, crossing(table, p, group, in.arc, io.inv_pixel, lo, hi, need));
        }
        group.top = _mm512_mask_add_epi32(group.top, act, group.top, one);
        const __m512i at = _mm512_add_epi32(group.top, group.slot);
        _mm512_mask_i32scatter_epi32(source, act, at, jv, 4);
        _mm512_mask_i32scatter_epi32(start, act, at, s, 4);
        group.ti = _mm512_mask_mov_epi32(group.ti, act, jv);
        group.tz = _mm512_mask_mov_epi32(group.tz, act, s);
        group.tf = _mm512_mask_mov_ps(group.tf, act, p.fj);
    }
    alignas(64) int tops[simd_lanes];
    _mm512_store_si512(tops, _mm512_sub_epi32(group.top, minus_one));
    for (int a = 0; a < io.lanes; ++a)
        count[io.first_lane + a] = tops[a];
}

/// Raises one target row on the cells of m where v is higher.
BASSO_AVX512_INLINE void raise16(const RowTarget& target, int x0, __m512 v, __m512i source,
                                 __mmask16 m)
{
    const __m512 old = _mm512_maskz_loadu_ps(m, target.value + x0);
    const __mmask16 up = _mm512_mask_cmp_ps_mask(m, v, old, _CMP_GT_OQ);
    _mm512_mask_storeu_ps(target.value + x0, up, v);
    if (target.arg)
        _mm512_mask_storeu_epi32(target.arg + x0, up, source);
}

} // namespace

BASSO_AVX512 void simd_sweep(const SimdSweep& in)
{
    note_simd_ran();
    const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __m512i one = _mm512_set1_epi32(1);
    // Bits 0..x set in lane x: the entries starting at or before x0 + x.
    const __m512i up_to = _mm512_sub_epi32(_mm512_sllv_epi32(_mm512_set1_epi32(2), iota), one);
    const __m512i w = _mm512_set1_epi32(in.w);
    const __m512i minus_w = _mm512_set1_epi32(-in.w);
    const __m512i base = _mm512_set1_epi32(in.source_base);
    const __m512i never = _mm512_set1_epi32(std::numeric_limits<int>::max());
    // k: the last entry starting before the block (-1: none).
    int k =
        static_cast<int>(std::lower_bound(in.start, in.start + in.count, in.x_begin) - in.start) -
        1;
    for (int x0 = in.x_begin; x0 < in.x_end; x0 += simd_lanes) {
        // Where the owner's reach ended before the block, the cells up to the
        // next entry are a gap (pruned sources): jump it.
        if (k >= 0 && in.source[k] + in.shift + in.w < x0) {
            if (k + 1 >= in.count)
                break;
            x0 = in.start[k + 1];
            if (x0 >= in.x_end)
                break;
        }
        if (in.live) {
            // No source left in the envelope can raise a cell of a dead
            // chunk: jump to the next live one.
            int c = std::max(0, (x0 - in.live_origin) / prune_block);
            while (c < in.live_chunks && !in.live[c])
                ++c;
            const int x_live = std::max(x0, in.live_origin + c * prune_block);
            if (c >= in.live_chunks || x_live >= in.x_end)
                break;
            if (x_live > x0) {
                x0 = x_live;
                while (k + 1 < in.count && in.start[k + 1] < x0)
                    ++k;
            }
        }
        const int cells = std::min(simd_lanes, in.x_end - x0);
        const __mmask16 valid = static_cast<__mmask16>((1u << cells) - 1u);
        const int left = in.count - (k + 1);
        const __mmask16 loadable =
            left >= simd_lanes ? __mmask16(0xffff) : static_cast<__mmask16>((1u << left) - 1u);
        // The entries starting in the block (at most one per cell) as bits.
        const __m512i starts = _mm512_mask_loadu_epi32(never, loadable, in.start + k + 1);
        const __m512i at = _mm512_sub_epi32(starts, _mm512_set1_epi32(x0));
        const __mmask16 inside = _mm512_cmplt_epu32_mask(at, _mm512_set1_epi32(simd_lanes));
        const unsigned bits =
            static_cast<unsigned>(_mm512_reduce_or_epi32(_mm512_maskz_sllv_epi32(inside, one, at)));
        const __m512i owner = _mm512_add_epi32(
            _mm512_set1_epi32(k), _mm512_popcnt_epi32(_mm512_and_si512(
                                      _mm512_set1_epi32(static_cast<int>(bits)), up_to)));
        const __m512i source =
            _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), valid, owner, in.source, 4);
        const __m512i x = _mm512_add_epi32(_mm512_set1_epi32(x0), iota);
        const __m512i d =
            _mm512_sub_epi32(x, _mm512_add_epi32(source, _mm512_set1_epi32(in.shift)));
        const __mmask16 reach = _mm512_mask_cmple_epi32_mask(valid, d, w) &
                                _mm512_cmpge_epi32_mask(d, minus_w); // else a gap
        const __m512 fv = _mm512_mask_i32gather_ps(_mm512_setzero_ps(), reach, source, in.f, 4);
        const __m512 gv = _mm512_mask_i32gather_ps(_mm512_setzero_ps(), reach, d, in.g, 4);
        const __m512 v = _mm512_sub_ps(fv, gv);
        const __m512i named = _mm512_add_epi32(source, base);
        raise16(in.first, x0, v, named, reach);
        if (in.second.value)
            raise16(in.second, x0, v, named, reach);
        k += __builtin_popcount(bits);
    }
}

void simd_build(const SimdBuild& in, int capacity, int* source, int* start, int* count)
{
    note_simd_ran();
    int blocks = 0;
    for (int a = 0; a < in.lane_count; ++a)
        blocks = std::max(blocks, (in.j_end[a] + prune_block - 1) / prune_block);
    std::vector<std::uint16_t> skip_bits;
    const float inv_pixel = in.lane_count > 0 ? in.lanes[0].kernel->inv_pixel : 1.0f;
    for (int first = 0; first < in.lane_count; first += simd_lanes) {
        const int lanes = std::min(simd_lanes, in.lane_count - first);
        bool any_skip = false;
        for (int a = 0; a < lanes; ++a)
            any_skip = any_skip || in.lanes[first + a].skip;
        if (any_skip) {
            skip_bits.assign(static_cast<std::size_t>(blocks), 0);
            for (int a = 0; a < lanes; ++a)
                if (const std::uint8_t* skip = in.lanes[first + a].skip)
                    for (int b = in.j_begin[first + a] / prune_block; b < blocks; ++b)
                        skip_bits[b] |= skip[b] ? static_cast<std::uint16_t>(1u << a) : 0;
        }
        const std::size_t base =
            static_cast<std::size_t>(first / simd_lanes) * capacity * simd_lanes;
        const GroupIo io{&in,
                         first,
                         lanes,
                         capacity,
                         source + base,
                         start + base,
                         any_skip ? skip_bits.data() : nullptr,
                         inv_pixel};
        build_group(io, count);
    }
}

} // namespace basso::morph::detail

namespace basso::morph::testing {

bool cpu_has_avx512() noexcept
{
    return detail::cpu_has_simd();
}
void allow_avx512(bool allowed) noexcept
{
    detail::set_simd_allowed(allowed);
}
bool avx512_ran() noexcept
{
    return detail::g_simd_ran.load(std::memory_order_relaxed);
}
void reset_avx512_ran() noexcept
{
    detail::g_simd_ran.store(false, std::memory_order_relaxed);
}

} // namespace basso::morph::testing
