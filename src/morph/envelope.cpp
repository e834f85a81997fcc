#include "envelope.hpp"
#include "direct.hpp"
#include "envelope_simd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basso::morph::detail {

namespace {

/// Smallest x in [lo, hi) where `wins`, or hi: binary search on a monotone
/// predicate.
template <class Wins> int search(int lo, int hi, Wins wins)
{
    while (lo < hi) {
        const int mid = lo + (hi - lo) / 2;
        if (wins(mid))
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

/// Two sources of one row: i left of j, both alive on [lo, hi); i ends at hi.
struct Pair {
    const float* f;
    const float* g;
    int i, j, xi, xj;
    /// j at least as high as i at x.
    bool wins(int x) const { return f[j] - g[x - xj] >= f[i] - g[x - xi]; }
};

/// The first x in [lo, hi] where j wins (hi by definition), for any convex profile.
int general_crossing(const Pair& p, int lo, int hi)
{
    // Cheap ends first: a flat profile, or a source far above or below the
    // other, settles here without a search.
    if (p.wins(lo))
        return lo;
    if (!p.wins(hi - 1))
        return hi;
    return search(lo + 1, hi - 1, [&](int x) { return p.wins(x); });
}

/// The same for a ball's row profile. Divided by the pixel size the profile
/// is a circular arc of radius rho; equal circles centred (xi, fi/p) and
/// (xj, fj/p) meet on the perpendicular bisector of their centres, and the
/// upper intersection is the switch point. A guess well inside a cell is
/// taken as it is (its error is ~1e-4 cell); one near a cell boundary is
/// checked against the table at both sides and, when wrong, found by a
/// binary search. The SIMD build (envelope_simd.cpp) does exactly these
/// steps, so both give the same envelopes bit for bit.
int arc_crossing(const Pair& p, const RowKernel& kernel, int lo, int hi)
{
    const float da = (p.f[p.j] - p.f[p.i]) * kernel.inv_pixel;
    const float dx = static_cast<float>(p.xj - p.xi);
    const float length2 = dx * dx + da * da;
    const float room = kernel.rho2 - 0.25f * length2;
    // No crossing of the upper halves (the circles do not meet, or meet on
    // the lower half of the higher one): the higher arc wins wherever both
    // exist. Near the limit rounding could say so wrongly: checked below.
    const bool none = room < 0.0f || room * dx * dx < 0.25f * da * da * length2;
    int s = da > 0.0f ? lo : hi;
    if (!none) {
        const float xc = 0.5f * static_cast<float>(p.xi + p.xj) - da * std::sqrt(room / length2);
        const float floor_xc = std::floor(xc);
        const float fraction = xc - floor_xc;
        // floor(xc) + 1 in [lo, hi]; saturated first so the conversion is safe.
        const float clamped =
            std::min(std::max(floor_xc, static_cast<float>(lo - 1)), static_cast<float>(hi));
        s = std::clamp(static_cast<int>(clamped) + 1, lo, hi);
        if (fraction > 0.01f && fraction < 0.99f)
            return s;
    }
    const auto wins = [&](int x) { return p.wins(x); };
    if (s > lo && p.wins(s - 1))
        return search(lo, s - 1, wins);
    if (s < hi && !p.wins(s))
        return search(s + 1, hi, wins);
    return s;
}

/// Raises the target to v at x, recording the source when it has an arg row.
template <bool with_arg> inline void raise(const RowTarget& target, int x, float v, int source)
{
    if constexpr (with_arg) {
        target.update(x, v, source);
    } else {
        target.value[x] = std::max(target.value[x], v);
    }
}

} // namespace

template <bool arc>
void RowEnvelopes::build(const float* f, int shift, const std::vector<Lane>& lanes, int first_lane)
{
    const int lane_count = static_cast<int>(lanes.size());
    const int j_begin = *std::min_element(m_j_begin.begin() + first_lane, m_j_begin.end());
    const int j_end = *std::max_element(m_j_end.begin() + first_lane, m_j_end.end());
    for (int j = j_begin; j < j_end; ++j) {
        if (!(f[j] > -std::numeric_limits<float>::infinity()))
            continue; // no material: -inf (or NaN)
        const int xj = j + shift;
        for (int a = first_lane; a < lane_count; ++a) {
            if (j < m_j_begin[a] || j >= m_j_end[a] ||
                (lanes[a].skip && lanes[a].skip[j / prune_block]))
                continue;
            const RowKernel& kernel = *lanes[a].kernel;
            const int w = kernel.w;
            const float* g = kernel.g;
            int* source = m_source.data() + static_cast<std::size_t>(a) * m_capacity;
            int* start = m_start.data() + static_cast<std::size_t>(a) * m_capacity;
            int top = m_count[a] - 1;
            int s = xj - w;
            while (top >= 0) {
                const int i = source[top];
                const int xi = i + shift;
                const int z = start[top];
                // j at least as high where i starts to win: i never wins again.
                if (z >= xj - w && f[j] - g[z - xj] >= f[i] - g[z - xi]) {
                    --top;
                    continue;
                }
                const int lo = std::max(z + 1, xj - w);
                const int hi = xi + w + 1;
                if (lo >= hi) {
                    s = lo;
                } else {
                    const Pair pair{f, g, i, j, xi, xj};
                    s = arc ? arc_crossing(pair, kernel, lo, hi) : general_crossing(pair, lo, hi);
                }
                break;
            }
            ++top;
            source[top] = j;
            start[top] = s;
            m_count[a] = top + 1;
        }
    }
}

template <bool with_arg>
void RowEnvelopes::sweep(const float* f, int shift, const Lane& lane, int a, int x_begin, int x_end,
                         int source_base) const
{
    const int count = m_count[a];
    if (count == 0)
        return;
    const int w = lane.kernel->w;
    const float* g = lane.kernel->g;
    const int* source = m_source.data() + static_cast<std::size_t>(a) * m_capacity;
    const int* start = m_start.data() + static_cast<std::size_t>(a) * m_capacity;
    const int top = count - 1;
    x_begin = std::max(x_begin, start[0]);
    x_end = std::min(x_end, source[top] + shift + w + 1);
    if (x_begin >= x_end)
        return;
    if (simd_build_available()) {
        simd_sweep(SimdSweep{f, g, w, shift, source, start, count, x_begin, x_end, lane.first,
                             lane.second, source_base, lane.live, lane.live_origin,
                             lane.live_chunks});
        return;
    }
    int k = static_cast<int>(std::upper_bound(start, start + count, x_begin) - start) - 1;
    // Starts strictly increase, so every source owns at least one cell and
    // the owner advances by at most one per cell: a branch-free step.
    for (int x = x_begin; x < x_end; ++x) {
        k += (k < top && start[k + 1] <= x) ? 1 : 0;
        const int i = source[k];
        const int d = x - (i + shift);
        if (d > w || d < -w)
            continue; // a gap: no source reaches x
        const float v = f[i] - g[d];
        raise<with_arg>(lane.first, x, v, source_base + i);
        if (lane.second.value)
            raise<with_arg>(lane.second, x, v, source_base + i);
    }
}

void RowEnvelopes::accumulate(const float* f, int n, int shift, const std::vector<Lane>& lanes,
                              int x_begin, int x_end, int source_base)
{
    // Narrow kernels directly, the others through their envelopes.
    m_rest.clear();
    const int w_max = direct_max_w();
    int w_direct = -1;
    for (const Lane& lane : lanes)
        if (lane.kernel->w <= w_max)
            w_direct = std::max(w_direct, lane.kernel->w);
        else
            m_rest.push_back(lane);
    if (w_direct >= 0 && x_begin < x_end) {
        // The sources every direct cell reaches, -inf where there is no
        // material (or NaN) and beyond the row.
        const int j_lo = x_begin - shift - w_direct;
        const int count = x_end - x_begin + 2 * w_direct;
        m_padded.resize(static_cast<std::size_t>(count + direct_padding));
        for (int i = 0; i < count + direct_padding; ++i) {
            const int j = j_lo + i;
            const float v = j >= 0 && j < n ? f[j] : -std::numeric_limits<float>::infinity();
            m_padded[static_cast<std::size_t>(i)] = v > -std::numeric_limits<float>::infinity()
                                                        ? v
                                                        : -std::numeric_limits<float>::infinity();
        }
        for (const Lane& lane : lanes)
            if (lane.kernel->w <= w_max)
                direct_row(DirectRow{m_padded.data(), j_lo, shift, lane.kernel->g, lane.kernel->w,
                                     x_begin, x_end, lane.first, lane.second, source_base,
                                     lane.live, lane.live_origin, lane.live_chunks});
    }
    envelopes(f, n, shift, m_rest, x_begin, x_end, source_base);
}

void RowEnvelopes::envelopes(const float* f, int n, int shift, const std::vector<Lane>& lanes,
                             int x_begin, int x_end, int source_base)
{
    const std::size_t lane_count = lanes.size();
    if (lane_count == 0)
        return;
    m_j_begin.resize(lane_count);
    m_j_end.resize(lane_count);
    m_count.assign(lane_count, 0);
    bool any = false;
    for (std::size_t a = 0; a < lane_count; ++a) {
        // Only sources whose footprint meets [x_begin, x_end) matter.
        const int w = lanes[a].kernel->w;
        m_j_begin[a] = std::max(0, x_begin - w - shift);
        m_j_end[a] = std::max(m_j_begin[a], std::min(n, x_end + w - shift));
        any = any || m_j_end[a] > m_j_begin[a];
    }
    if (!any)
        return;
    // One entry more than a lane can push, and whole SIMD groups (see
    // simd_padding).
    const int group = simd_lanes();
    m_capacity = *std::max_element(m_j_end.begin(), m_j_end.end()) -
                 *std::min_element(m_j_begin.begin(), m_j_begin.end()) + 1;
    const std::size_t groups_of = group > 0 ? (lane_count + group - 1) / group * group : lane_count;
    m_source.resize(groups_of * static_cast<std::size_t>(m_capacity) + simd_padding);
    m_start.resize(m_source.size());
    // Whole groups of the vector's lanes in SIMD; a remainder of a few
    // lanes is cheaper as scalar chains.
    int scalar_from = 0;
    if (lanes[0].kernel->table && group > 0) {
        const int count = static_cast<int>(lane_count);
        const int rest = count % group;
        scalar_from = rest < simd_min_lanes(group) ? count - rest : count;
        const SimdBuild in{f,
                           shift,
                           lanes.data(),
                           scalar_from,
                           m_j_begin.data(),
                           m_j_end.data(),
                           lanes[0].kernel->table,
                           lanes[0].kernel->arc};
        simd_build(in, m_capacity, m_source.data(), m_start.data(), m_count.data());
    }
    if (scalar_from < static_cast<int>(lane_count)) {
        if (lanes[0].kernel->arc)
            build<true>(f, shift, lanes, scalar_from);
        else
            build<false>(f, shift, lanes, scalar_from);
    }
    for (std::size_t a = 0; a < lane_count; ++a) {
        if (lanes[a].first.arg)
            sweep<true>(f, shift, lanes[a], static_cast<int>(a), x_begin, x_end, source_base);
        else
            sweep<false>(f, shift, lanes[a], static_cast<int>(a), x_begin, x_end, source_base);
    }
}

} // namespace basso::morph::detail
