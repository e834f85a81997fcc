// The SIMD direct row transform (direct.hpp), compiled by Highway once per
// target (foreach_target.h re-includes this file) and dispatched at run time
// to the target envelope_simd.cpp's selection chose.

#include "simd_targets.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "morph/direct_simd.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include <hwy/highway.h>

#include "direct.hpp"
#include "envelope_simd.hpp"

#include <algorithm>
#include <limits>

HWY_BEFORE_NAMESPACE();
namespace basso::morph::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;

/// Raises `cells` cells of the target from x0 where v is higher (a shorter
/// tail goes through a buffer, so nothing past the row is touched).
HWY_INLINE void raise(const RowTarget& target, int x0, int cells, VF v, VI source)
{
    const DF df;
    const DI di;
    constexpr int max_lanes = 32;
    float* value = target.value + x0;
    int* arg = target.arg ? target.arg + x0 : nullptr;
    alignas(64) float value_tail[max_lanes];
    alignas(64) int arg_tail[max_lanes];
    const bool tail = cells < static_cast<int>(hn::Lanes(df));
    if (tail) {
        std::copy(value, value + cells, value_tail);
        value = value_tail;
        if (arg) {
            std::copy(arg, arg + cells, arg_tail);
            arg = arg_tail;
        }
    }
    const VF old = hn::LoadU(df, value);
    const auto up = hn::Gt(v, old);
    hn::StoreU(hn::IfThenElse(up, v, old), df, value);
    if (arg) {
        const VI old_arg = hn::LoadU(di, arg);
        hn::StoreU(hn::IfThenElse(hn::RebindMask(di, up), source, old_arg), di, arg);
    }
    if (tail) {
        std::copy(value_tail, value_tail + cells, target.value + x0);
        if (arg)
            std::copy(arg_tail, arg_tail + cells, target.arg + x0);
    }
}

/// `blocks` vectors of cells from x0 (blocks = 1 or 2: two independent
/// maxima share each tap's broadcast and hide the max's latency). k runs up
/// and a strict comparison keeps the first maximum: the largest source index.
template <int blocks, bool with_arg>
HWY_INLINE void direct_cells(const DirectRow& in, int x0, int cells)
{
    const DF df;
    const DI di;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const float* p = in.f + (x0 - in.shift - in.j_lo);
    const VF minus_inf = hn::Set(df, -std::numeric_limits<float>::infinity());
    VF best[blocks];
    VI best_k[blocks];
    for (int b = 0; b < blocks; ++b) {
        best[b] = minus_inf;
        best_k[b] = hn::Zero(di);
    }
    for (int k = -in.w; k <= in.w; ++k) {
        const VF g = hn::Set(df, in.g[k]);
        for (int b = 0; b < blocks; ++b) {
            const VF v = hn::Sub(hn::LoadU(df, p - k + b * lanes), g);
            if constexpr (with_arg) {
                const auto up = hn::Gt(v, best[b]);
                best[b] = hn::IfThenElse(up, v, best[b]);
                best_k[b] = hn::IfThenElse(hn::RebindMask(di, up), hn::Set(di, k), best_k[b]);
            } else {
                best[b] = hn::Max(best[b], v);
            }
        }
    }
    const VI iota = hn::Iota(di, 0);
    for (int b = 0; b < blocks; ++b) {
        const int n = std::min(lanes, cells - b * lanes);
        if (n <= 0)
            break;
        const VI source = hn::Sub(
            hn::Add(hn::Set(di, in.source_base + x0 + b * lanes - in.shift), iota), best_k[b]);
        raise(in.first, x0 + b * lanes, n, best[b], source);
        if (in.second.value)
            raise(in.second, x0 + b * lanes, n, best[b], source);
    }
}

template <bool with_arg> void direct_lane(const DirectRow& in)
{
    const int lanes = static_cast<int>(hn::Lanes(DF()));
    for (int x0 = in.x_begin; x0 < in.x_end;) {
        const int left = in.x_end - x0;
        if (left > lanes) {
            const int cells = std::min(left, 2 * lanes);
            if (any_live(in, x0, x0 + cells - 1))
                direct_cells<2, with_arg>(in, x0, cells);
            x0 += cells;
        } else {
            if (any_live(in, x0, x0 + left - 1))
                direct_cells<1, with_arg>(in, x0, left);
            x0 += left;
        }
    }
}

void SimdDirectOne(const DirectRow& in)
{
    note_simd_ran(HWY_TARGET);
    if (in.first.arg)
        direct_lane<true>(in);
    else
        direct_lane<false>(in);
}

} // namespace HWY_NAMESPACE
} // namespace basso::morph::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace basso::morph::detail {

HWY_EXPORT(SimdDirectOne);

void simd_direct(const DirectRow& row)
{
    HWY_DYNAMIC_DISPATCH(SimdDirectOne)(row);
}

} // namespace basso::morph::detail
#endif
