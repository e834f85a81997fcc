#include "direct.hpp"

#include "envelope_simd.hpp"

#include "basso/morph/testing.hpp"

#include <algorithm>
#include <atomic>
#include <limits>

namespace basso::morph::detail {

namespace {

std::atomic<int> g_direct_max_w{default_direct_max_w};

int floor_div(int a, int b) noexcept
{
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

/// The scalar transform: k ascending (source index descending) and a strict
/// comparison, so the largest source index wins among equal values.
template <bool with_arg> void direct_scalar(const DirectRow& in)
{
    for (int x = in.x_begin; x < in.x_end; ++x) {
        if ((x - in.x_begin) % prune_block == 0 &&
            !any_live(in, x, std::min(in.x_end, x + prune_block) - 1)) {
            x += prune_block - 1;
            continue;
        }
        const float* p = in.f + (x - in.shift - in.j_lo);
        float best = -std::numeric_limits<float>::infinity();
        int best_k = 0;
        for (int k = -in.w; k <= in.w; ++k) {
            const float v = p[-k] - in.g[k];
            if (v > best) {
                best = v;
                best_k = k;
            }
        }
        const int source = in.source_base + x - in.shift - best_k;
        for (const RowTarget* t : {&in.first, &in.second}) {
            if (!t->value)
                continue;
            if constexpr (with_arg)
                t->update(x, best, source);
            else if (best > t->value[x])
                t->value[x] = best;
        }
    }
}

} // namespace

int direct_max_w() noexcept
{
    return g_direct_max_w.load(std::memory_order_relaxed);
}

bool any_live(const DirectRow& row, int x0, int x1) noexcept
{
    if (!row.live)
        return true;
    const int last = row.live_chunks - 1;
    const int c0 = std::clamp(floor_div(x0 - row.live_origin, prune_block), 0, last);
    const int c1 = std::clamp(floor_div(x1 - row.live_origin, prune_block), 0, last);
    for (int c = c0; c <= c1; ++c)
        if (row.live[c])
            return true;
    return false;
}

void direct_row(const DirectRow& row)
{
    if (row.x_begin >= row.x_end)
        return;
    if (simd_lanes() > 0)
        simd_direct(row);
    else if (row.first.arg)
        direct_scalar<true>(row);
    else
        direct_scalar<false>(row);
}

} // namespace basso::morph::detail

namespace basso::morph::testing {

int set_direct_max_w(int half_width) noexcept
{
    return detail::g_direct_max_w.exchange(half_width, std::memory_order_relaxed);
}

} // namespace basso::morph::testing
