// The SIMD build and sweep of RowEnvelopes (envelope_simd.hpp), compiled by
// Highway once per target (foreach_target.h re-includes this file) and
// dispatched at run time. Highway 1.0 has no masked gathers or scatters:
// masked-out lanes gather from an index that is always valid, and scatter
// one entry past their stack top (the padding of envelope_simd.hpp).

#include "simd_targets.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "morph/envelope_simd.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include <hwy/highway.h>

#include "envelope_simd.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

HWY_BEFORE_NAMESPACE();
namespace basso::morph::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using MI = hn::Mask<DI>;

/// Lanes of a >= b (Highway 1.0 compares integers with < and > only).
HWY_INLINE MI at_least(VI a, VI b)
{
    return hn::Not(hn::Lt(a, b));
}

/// The group size of this target: its float lanes (0: no real SIMD, or more
/// lanes than the 32 bits the build's skip flags and the sweep's start bits
/// hold).
int GroupLanes()
{
    if (HWY_TARGET == HWY_EMU128 || HWY_TARGET == HWY_SCALAR)
        return 0;
    const int lanes = static_cast<int>(hn::Lanes(DF()));
    return lanes <= 32 ? lanes : 0;
}

std::int64_t TargetBit()
{
    return HWY_TARGET;
}

/// One group of lanes: per-lane kernel constants and the tops of the stacks
/// (source, start, value), kept in registers.
struct Group {
    VI w, g0;  // half-width; index of g[0] in the shared table
    VF rho2;   // ball: rho^2 in cells^2
    VI top;    // stack top index (-1: empty)
    VI ti, tz; // top source index, where it starts to win
    VF tf;     // f at the top source
    VI slot;   // where the lane's stack begins: lane number * capacity
};

/// The pair of one crossing: the later source j (same in every lane) and the
/// earlier source i (each lane's stack top).
struct Pair {
    VI xj, xi, g0;
    VF fj, fi;
};

/// Lanes of m where j is at least as high as i at x (x valid for both in m).
HWY_INLINE MI wins(const float* table, const Pair& p, VI x, MI m)
{
    const DF df;
    const DI di;
    const VI at_j = hn::IfThenElse(m, hn::Add(p.g0, hn::Sub(x, p.xj)), p.g0);
    const VI at_i = hn::IfThenElse(m, hn::Add(p.g0, hn::Sub(x, p.xi)), p.g0);
    const VF gj = hn::GatherIndex(df, table, at_j);
    const VF gi = hn::GatherIndex(df, table, at_i);
    return hn::And(m, hn::RebindMask(di, hn::Ge(hn::Sub(p.fj, gj), hn::Sub(p.fi, gi))));
}

/// First x in [lo, hi) where j wins, or hi, in the lanes of m (the scalar
/// build's binary search, step for step).
HWY_INLINE VI search(const float* table, const Pair& p, VI lo, VI hi, MI m)
{
    const DI di;
    const VI one = hn::Set(di, 1);
    for (;;) {
        const MI open = hn::And(m, hn::Lt(lo, hi));
        if (hn::AllFalse(di, open))
            return lo;
        const VI mid = hn::ShiftRight<1>(hn::Add(lo, hi));
        const MI yes = wins(table, p, mid, open);
        hi = hn::IfThenElse(yes, mid, hi);
        lo = hn::IfThenElse(hn::AndNot(yes, open), hn::Add(mid, one), lo);
    }
}

/// The switch points of the lanes in m: first x in [lo, hi) where j wins,
/// or hi (general_crossing and arc_crossing of envelope.cpp).
HWY_INLINE VI crossing(const float* table, const Pair& p, const Group& group, bool arc,
                       float inv_pixel, VI lo, VI hi, MI m)
{
    const DF df;
    const DI di;
    const VI one = hn::Set(di, 1);
    if (!arc) {
        // Cheap ends first: flat profiles and sources far above or below
        // the other settle here.
        const MI at_lo = wins(table, p, lo, m);
        const VI last = hn::Sub(hi, one);
        const MI inner = wins(table, p, last, hn::AndNot(at_lo, m));
        VI s = hn::IfThenElse(at_lo, lo, hi);
        if (!hn::AllFalse(di, inner))
            s = hn::IfThenElse(inner, search(table, p, hn::Add(lo, one), last, inner), s);
        return s;
    }
    // The ball's closed-form switch point, the float expressions of
    // arc_crossing in the same order.
    const VF da = hn::Mul(hn::Sub(p.fj, p.fi), hn::Set(df, inv_pixel));
    const VF dx = hn::ConvertTo(df, hn::Sub(p.xj, p.xi));
    const VF length2 = hn::Add(hn::Mul(dx, dx), hn::Mul(da, da));
    const VF quarter = hn::Set(df, 0.25f);
    const VF room = hn::Sub(group.rho2, hn::Mul(quarter, length2));
    const VF lhs = hn::Mul(hn::Mul(room, dx), dx);
    const VF rhs = hn::Mul(hn::Mul(hn::Mul(quarter, da), da), length2);
    const VF zero = hn::Zero(df);
    const MI none = hn::RebindMask(di, hn::Or(hn::Lt(room, zero), hn::Lt(lhs, rhs)));
    const VF half_sum = hn::Mul(hn::Set(df, 0.5f), hn::ConvertTo(df, hn::Add(p.xi, p.xj)));
    const VF root = hn::Sqrt(hn::Div(hn::Max(room, zero), length2));
    const VF xc = hn::Sub(half_sum, hn::Mul(da, root));
    const VF floor_xc = hn::Floor(xc);
    const VF fraction = hn::Sub(xc, floor_xc);
    const MI inside = hn::RebindMask(
        di, hn::And(hn::Gt(fraction, hn::Set(df, 0.01f)), hn::Lt(fraction, hn::Set(df, 0.99f))));
    // floor(xc) + 1 clamped to [lo, hi]; saturated first so the conversion is safe.
    const VF clamped =
        hn::Min(hn::Max(floor_xc, hn::ConvertTo(df, hn::Sub(lo, one))), hn::ConvertTo(df, hi));
    VI s = hn::Add(hn::ConvertTo(di, clamped), one);
    s = hn::Min(hn::Max(s, lo), hi);
    // No crossing of the upper halves: the higher source wins throughout.
    const MI higher = hn::RebindMask(di, hn::Gt(da, zero));
    s = hn::IfThenElse(hn::And(none, higher), lo, s);
    s = hn::IfThenElse(hn::AndNot(higher, none), hi, s);
    m = hn::AndNot(hn::AndNot(none, inside), m); // trusted: inside and not none
    if (hn::AllFalse(di, m))
        return s;
    const VI before = hn::Sub(s, one);
    // Wrong when j already wins one cell earlier, or not yet at s.
    const MI early = wins(table, p, before, hn::And(m, hn::Gt(s, lo)));
    const MI late = hn::AndNot(early, hn::And(m, hn::Lt(s, hi)));
    const MI later = hn::AndNot(wins(table, p, s, late), late);
    const MI wrong = hn::Or(early, later);
    if (hn::AllFalse(di, wrong))
        return s;
    // Early: the answer is in [lo, s - 1]; late: in [s + 1, hi].
    const VI search_lo = hn::IfThenElse(early, lo, hn::Add(s, one));
    const VI search_hi = hn::IfThenElse(early, before, hi);
    return hn::IfThenElse(wrong, search(table, p, search_lo, search_hi, wrong), s);
}

struct GroupIo {
    const SimdBuild* in;
    int first_lane, lanes, capacity;
    int* source;
    int* start;
    const std::uint32_t* skip_bits; // per source block: lanes to skip
    float inv_pixel;
};

void build_group(const GroupIo& io, int* count)
{
    const DF df;
    const DI di;
    const DU du;
    const SimdBuild& in = *io.in;
    const float* f = in.f;
    const float* table = in.table;
    constexpr int max_lanes = 32;
    alignas(64) int w[max_lanes] = {}, g0[max_lanes] = {}, jb[max_lanes] = {}, je[max_lanes] = {};
    alignas(64) float rho2[max_lanes] = {};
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
    const VI zero = hn::Zero(di);
    const VI one = hn::Set(di, 1);
    Group group;
    group.w = hn::Load(di, w);
    group.g0 = hn::Load(di, g0);
    group.rho2 = hn::Load(df, rho2);
    group.top = hn::Set(di, -1);
    group.ti = group.tz = zero;
    group.tf = hn::Zero(df);
    group.slot = hn::Mul(hn::Iota(di, 0), hn::Set(di, io.capacity));
    const auto lane_bit = hn::Shl(hn::Set(du, 1u), hn::BitCast(du, hn::Iota(di, 0)));
    const VI jb_v = hn::Load(di, jb);
    const VI je_v = hn::Load(di, je);
    const VI shift = hn::Set(di, in.shift);
    const MI live = hn::FirstN(di, static_cast<std::size_t>(io.lanes));
    int* source = io.source;
    int* start = io.start;
    for (int j = j_lo; j < j_hi; ++j) {
        const float fj = f[j];
        if (!(fj > -std::numeric_limits<float>::infinity()))
            continue; // no material: -inf (or NaN)
        const VI jv = hn::Set(di, j);
        MI act = hn::And(live, hn::And(at_least(jv, jb_v), hn::Lt(jv, je_v)));
        if (io.skip_bits) {
            const auto skipped = hn::And(hn::Set(du, io.skip_bits[j / prune_block]), lane_bit);
            act = hn::And(act, hn::RebindMask(di, hn::Eq(skipped, hn::Zero(du))));
        }
        if (hn::AllFalse(di, act))
            continue;
        Pair p;
        p.xj = hn::Set(di, j + in.shift);
        p.fj = hn::Set(df, fj);
        p.g0 = group.g0;
        const VI left = hn::Sub(p.xj, group.w); // j's first cell
        // Pop every top that j beats where that top starts to win.
        MI pending = hn::And(act, at_least(group.top, zero));
        MI stopped = hn::FirstN(di, 0);
        while (!hn::AllFalse(di, pending)) {
            p.xi = hn::Add(group.ti, shift);
            p.fi = group.tf;
            const MI reach = hn::And(pending, at_least(group.tz, left));
            const MI pop = wins(table, p, group.tz, reach);
            stopped = hn::Or(stopped, hn::AndNot(pop, pending));
            if (hn::AllFalse(di, pop))
                break;
            group.top = hn::IfThenElse(pop, hn::Sub(group.top, one), group.top);
            pending = hn::And(pop, at_least(group.top, zero));
            const VI at = hn::IfThenElse(pending, hn::Add(group.top, group.slot), group.slot);
            group.ti = hn::IfThenElse(pending, hn::GatherIndex(di, source, at), group.ti);
            group.tz = hn::IfThenElse(pending, hn::GatherIndex(di, start, at), group.tz);
            group.tf = hn::IfThenElse(hn::RebindMask(df, pending), hn::GatherIndex(df, f, group.ti),
                                      group.tf);
        }
        VI s = left; // an empty stack: j wins from its first cell
        if (!hn::AllFalse(di, stopped)) {
            p.xi = hn::Add(group.ti, shift);
            p.fi = group.tf;
            const VI lo = hn::Max(hn::Add(group.tz, one), left);
            const VI hi = hn::Add(hn::Add(p.xi, group.w), one);
            const MI gap = hn::And(stopped, at_least(lo, hi));
            s = hn::IfThenElse(gap, lo, s);
            const MI need = hn::AndNot(gap, stopped);
            if (!hn::AllFalse(di, need))
                s = hn::IfThenElse(
                    need, crossing(table, p, group, in.arc, io.inv_pixel, lo, hi, need), s);
        }
        // Push j in the active lanes; the others write one entry past their
        // top, which is no entry of theirs (padding).
        group.top = hn::IfThenElse(act, hn::Add(group.top, one), group.top);
        const VI at = hn::Add(hn::IfThenElse(act, group.top, hn::Add(group.top, one)), group.slot);
        hn::ScatterIndex(jv, di, source, at);
        hn::ScatterIndex(s, di, start, at);
        group.ti = hn::IfThenElse(act, jv, group.ti);
        group.tz = hn::IfThenElse(act, s, group.tz);
        group.tf = hn::IfThenElse(hn::RebindMask(df, act), p.fj, group.tf);
    }
    alignas(64) int tops[max_lanes];
    hn::Store(hn::Add(group.top, one), di, tops);
    for (int a = 0; a < io.lanes; ++a)
        count[io.first_lane + a] = tops[a];
}

void SimdBuildAll(const SimdBuild& in, int capacity, int* source, int* start, int* count)
{
    note_simd_ran(HWY_TARGET);
    const int group_lanes = static_cast<int>(hn::Lanes(DF()));
    int blocks = 0;
    for (int a = 0; a < in.lane_count; ++a)
        blocks = std::max(blocks, (in.j_end[a] + prune_block - 1) / prune_block);
    std::vector<std::uint32_t> skip_bits;
    const float inv_pixel = in.lane_count > 0 ? in.lanes[0].kernel->inv_pixel : 1.0f;
    for (int first = 0; first < in.lane_count; first += group_lanes) {
        const int lanes = std::min(group_lanes, in.lane_count - first);
        bool any_skip = false;
        for (int a = 0; a < lanes; ++a)
            any_skip = any_skip || in.lanes[first + a].skip;
        if (any_skip) {
            skip_bits.assign(static_cast<std::size_t>(blocks), 0);
            for (int a = 0; a < lanes; ++a)
                if (const std::uint8_t* skip = in.lanes[first + a].skip)
                    for (int b = in.j_begin[first + a] / prune_block; b < blocks; ++b)
                        skip_bits[b] |= skip[b] ? std::uint32_t{1} << a : 0u;
        }
        const std::size_t base = static_cast<std::size_t>(first) * capacity;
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

/// Raises one target row on the `cells` cells from x0 in the lanes of m
/// where v is higher. A whole vector is read and written back (the row
/// belongs to this thread); a shorter tail goes through a buffer.
HWY_INLINE void raise(const RowTarget& target, int x0, int cells, VF v, VI source, MI m)
{
    const DF df;
    const DI di;
    constexpr int max_lanes = 32;
    const int lanes = static_cast<int>(hn::Lanes(df));
    float* value = target.value + x0;
    int* arg = target.arg ? target.arg + x0 : nullptr;
    alignas(64) float value_tail[max_lanes];
    alignas(64) int arg_tail[max_lanes];
    const bool tail = cells < lanes;
    if (tail) {
        std::copy(value, value + cells, value_tail);
        value = value_tail;
        if (arg) {
            std::copy(arg, arg + cells, arg_tail);
            arg = arg_tail;
        }
    }
    const VF old = hn::LoadU(df, value);
    const auto up = hn::And(hn::RebindMask(df, m), hn::Gt(v, old));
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

void SimdSweepOne(const SimdSweep& in)
{
    note_simd_ran(HWY_TARGET);
    const DF df;
    const DI di;
    const DU du;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const VI iota = hn::Iota(di, 0);
    const VI zero = hn::Zero(di);
    // Bits 0..x set in lane x: the entries starting at or before x0 + x.
    const auto bit = hn::Shl(hn::Set(du, 1u), hn::BitCast(du, iota));
    const auto up_to = hn::Or(bit, hn::Sub(bit, hn::Set(du, 1u)));
    const VI w = hn::Set(di, in.w);
    const VI minus_w = hn::Set(di, -in.w);
    const VI base = hn::Set(di, in.source_base);
    const VI never = hn::Set(di, std::numeric_limits<int>::max());
    const VI block = hn::Set(di, lanes);
    // k: the last entry starting before the block (-1: none).
    int k =
        static_cast<int>(std::lower_bound(in.start, in.start + in.count, in.x_begin) - in.start) -
        1;
    for (int x0 = in.x_begin; x0 < in.x_end; x0 += lanes) {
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
        const int cells = std::min(lanes, in.x_end - x0);
        const MI valid = hn::FirstN(di, static_cast<std::size_t>(cells));
        const int left = in.count - (k + 1);
        const MI loadable = hn::FirstN(di, static_cast<std::size_t>(std::min(left, lanes)));
        // The entries starting in the block (at most one per cell) as bits.
        const VI starts = hn::IfThenElse(loadable, hn::LoadU(di, in.start + k + 1), never);
        const VI at = hn::Sub(starts, hn::Set(di, x0));
        const MI inside = hn::And(at_least(at, zero), hn::Lt(at, block));
        if (k >= 0 && hn::AllFalse(di, inside)) {
            // One owner for the whole block (k >= 0: start[0] <= x0): its
            // value is f[i] - g[d] for consecutive d, a plain load when the
            // vector lies inside g[-w..w].
            const int i = in.source[k];
            const int d0 = x0 - (i + in.shift);
            if (d0 >= -in.w && d0 + lanes - 1 <= in.w) {
                const VF v = hn::Sub(hn::Set(df, in.f[i]), hn::LoadU(df, in.g + d0));
                const VI named = hn::Set(di, in.source_base + i);
                raise(in.first, x0, cells, v, named, valid);
                if (in.second.value)
                    raise(in.second, x0, cells, v, named, valid);
                continue;
            }
        }
        const VI shifted = hn::IfThenElseZero(
            inside, hn::BitCast(di, hn::Shl(hn::Set(du, 1u),
                                            hn::BitCast(du, hn::IfThenElseZero(inside, at)))));
        const auto bits = hn::BitCast(du, hn::SumOfLanes(di, shifted));
        const VI owner =
            hn::Add(hn::Set(di, k), hn::BitCast(di, hn::PopulationCount(hn::And(bits, up_to))));
        const VI source =
            hn::GatherIndex(di, in.source, hn::IfThenElseZero(valid, hn::Max(owner, zero)));
        const VI x = hn::Add(hn::Set(di, x0), iota);
        const VI d = hn::Sub(x, hn::Add(source, hn::Set(di, in.shift)));
        const MI reach = hn::And(valid, hn::And(hn::Not(hn::Gt(d, w)), at_least(d, minus_w)));
        const VF fv = hn::GatherIndex(df, in.f, hn::IfThenElseZero(reach, source));
        const VF gv = hn::GatherIndex(df, in.g, hn::IfThenElseZero(reach, d));
        const VF v = hn::Sub(fv, gv);
        const VI named = hn::Add(source, base);
        raise(in.first, x0, cells, v, named, reach);
        if (in.second.value)
            raise(in.second, x0, cells, v, named, reach);
        k += static_cast<int>(hn::CountTrue(di, inside));
    }
}

} // namespace HWY_NAMESPACE
} // namespace basso::morph::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE

#include "basso/morph/testing.hpp"

#include <atomic>
#include <cctype>
#include <cstdlib>
#include <mutex>

namespace basso::morph::detail {

HWY_EXPORT(GroupLanes);
HWY_EXPORT(TargetBit);
HWY_EXPORT(SimdBuildAll);
HWY_EXPORT(SimdSweepOne);

namespace {

/// The SIMD targets compiled in (bits of HWY_TARGETS), without the emulated ones.
constexpr std::int64_t compiled_targets = HWY_TARGETS & ~(HWY_EMU128 | HWY_SCALAR);

std::atomic<int> g_lanes{-1};       // simd_lanes(); -1: not chosen yet
std::atomic<std::int64_t> g_ran{0}; // targets whose code ran since the reset
std::mutex g_select;
bool g_scalar = false; // "scalar" selected (under g_select)

std::string lower(std::string text)
{
    for (char& c : text)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

/// The target bit named `name` among those compiled in, or 0.
std::int64_t target_named(std::string name)
{
    name = lower(name);
    if (name == "avx512")
        name = "avx3";
    for (std::int64_t rest = compiled_targets; rest != 0; rest &= rest - 1) {
        const std::int64_t target = rest & -rest;
        if (lower(hwy::TargetName(target)) == name)
            return target;
    }
    return 0;
}

/// What the processor runs, without any selection in force.
std::int64_t cpu_targets()
{
    static const std::int64_t targets = [] {
        hwy::SetSupportedTargetsForTest(0);
        return hwy::SupportedTargets();
    }();
    return targets;
}

/// Applies a selection (under g_select); false: unknown or unavailable.
bool select(const std::string& name)
{
    const std::string key = lower(name);
    std::int64_t mock = 0;
    if (key == "scalar") {
        g_scalar = true;
    } else if (key == "best" || key.empty()) {
        g_scalar = false;
    } else {
        const std::int64_t target = target_named(key);
        if (!target || !(cpu_targets() & target))
            return false;
        g_scalar = false;
        mock = target;
    }
    cpu_targets();
    hwy::SetSupportedTargetsForTest(mock);
    g_lanes.store(g_scalar ? 0 : HWY_DYNAMIC_DISPATCH(GroupLanes)(), std::memory_order_relaxed);
    return true;
}

int choose_once()
{
    const std::lock_guard<std::mutex> lock(g_select);
    int lanes = g_lanes.load(std::memory_order_relaxed);
    if (lanes >= 0)
        return lanes;
    const char* env = std::getenv("BASSO_SIMD");
    if (!env || !select(env))
        select("best");
    return g_lanes.load(std::memory_order_relaxed);
}

} // namespace

int simd_lanes() noexcept
{
    const int lanes = g_lanes.load(std::memory_order_relaxed);
    return lanes >= 0 ? lanes : choose_once();
}

// Written once per reset only, so the threads do not fight over the line.
void note_simd_ran(std::int64_t target) noexcept
{
    if (!(g_ran.load(std::memory_order_relaxed) & target))
        g_ran.fetch_or(target, std::memory_order_relaxed);
}

void simd_build(const SimdBuild& in, int capacity, int* source, int* start, int* count)
{
    HWY_DYNAMIC_DISPATCH(SimdBuildAll)(in, capacity, source, start, count);
}

void simd_sweep(const SimdSweep& in)
{
    HWY_DYNAMIC_DISPATCH(SimdSweepOne)(in);
}

namespace {
/// The target HWY_DYNAMIC_DISPATCH calls now.
std::int64_t chosen_target()
{
    return HWY_DYNAMIC_DISPATCH(TargetBit)();
}
} // namespace

} // namespace basso::morph::detail

namespace basso::morph::testing {

std::vector<SimdTarget> simd_targets()
{
    std::vector<SimdTarget> targets;
    const std::int64_t cpu = detail::cpu_targets();
    for (std::int64_t rest = detail::compiled_targets; rest != 0; rest &= rest - 1) {
        const std::int64_t target = rest & -rest; // lower bits: better targets
        targets.push_back({detail::lower(hwy::TargetName(target)), (cpu & target) != 0});
    }
    return targets;
}

bool use_envelope_code(const std::string& name)
{
    detail::simd_lanes(); // BASSO_SIMD first, so that it does not undo this later
    const std::lock_guard<std::mutex> lock(detail::g_select);
    return detail::select(name);
}

std::string envelope_code()
{
    if (detail::simd_lanes() == 0)
        return "scalar";
    return detail::lower(hwy::TargetName(detail::chosen_target()));
}

std::string simd_ran()
{
    std::string names;
    const std::int64_t ran = detail::g_ran.load(std::memory_order_relaxed);
    for (std::int64_t rest = ran; rest != 0; rest &= rest - 1) {
        if (!names.empty())
            names.push_back('+');
        names.append(detail::lower(hwy::TargetName(rest & -rest)));
    }
    return names;
}

void reset_simd_ran() noexcept
{
    detail::g_ran.store(0, std::memory_order_relaxed);
}

} // namespace basso::morph::testing

#endif // HWY_ONCE
