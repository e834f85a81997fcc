#include "basso/design/tool_aware.hpp"

#include "basso/core/error.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/relief/filters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace basso::design {

namespace {

using Mask = std::vector<std::uint8_t>;

Mask mask_of(const HeightField& f)
{
    return Mask(f.mask().begin(), f.mask().end());
}

// The value at fine cell (r, c) of a field given per f x f block (cr x cc
// blocks, row-major), interpolated bilinearly between block centres (block
// i's centre is at fine coordinate (i + 0.5) f - 0.5). With f = 1 it is the
// field itself.
double at_fine(const std::vector<float>& g, int cr, int cc, int f, int r, int c)
{
    const double y = std::clamp((r + 0.5) / f - 0.5, 0.0, cr - 1.0);
    const double x = std::clamp((c + 0.5) / f - 0.5, 0.0, cc - 1.0);
    const int r0 = std::min(static_cast<int>(y), cr - 1), r1 = std::min(r0 + 1, cr - 1);
    const int c0 = std::min(static_cast<int>(x), cc - 1), c1 = std::min(c0 + 1, cc - 1);
    const double fy = y - r0, fx = x - c0;
    const auto v = [&](int i, int j) { return g[static_cast<std::size_t>(i) * cc + j]; };
    return (1 - fy) * ((1 - fx) * v(r0, c0) + fx * v(r0, c1)) +
           fy * ((1 - fx) * v(r1, c0) + fx * v(r1, c1));
}

// Normalised Gaussian smoothing of `v` over `mask` at a large sigma (px):
// the block sums of v and of the mask on a grid coarser by f = sigma / 4 are
// blurred at sigma / f and interpolated back, their ratio is the result.
// What this smooths at 5-10 tool radii (60-200 cells) has nothing finer than
// the blocks, and the cost no longer grows with sigma. 0 outside the mask.
std::vector<float> smooth(std::span<const float> v, const Mask& mask, int rows, int cols,
                          double sigma)
{
    const int f = std::max(1, static_cast<int>(sigma / 4.0));
    const int cr = (rows + f - 1) / f, cc = (cols + f - 1) / f;
    const auto at = [cc](int r, int c) { return static_cast<std::size_t>(r) * cc + c; };
    std::vector<float> num(static_cast<std::size_t>(cr) * cc, 0.0f), den(num.size(), 0.0f);
    // A block row per thread: each sum is taken in the same order as serially.
#pragma omp parallel for schedule(dynamic, 4)
    for (int br = 0; br < cr; ++br)
        for (int r = br * f; r < std::min(rows, br * f + f); ++r)
            for (int c = 0; c < cols; ++c) {
                const std::size_t k = static_cast<std::size_t>(r) * cols + c;
                if (mask[k]) {
                    num[at(br, c / f)] += v[k];
                    den[at(br, c / f)] += 1.0f;
                }
            }
    const Mask everywhere(num.size(), 1);
    std::span<float> fields[] = {num, den};
    relief::masked_blur(fields, everywhere, cr, cc, sigma / f);

    std::vector<float> out(v.size(), 0.0f);
#pragma omp parallel for schedule(dynamic, 8)
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const std::size_t k = static_cast<std::size_t>(r) * cols + c;
            if (!mask[k])
                continue;
            const double d = at_fine(den, cr, cc, f, r, c);
            out[k] = d > 1e-9 ? static_cast<float>(at_fine(num, cr, cc, f, r, c) / d) : v[k];
        }
    return out;
}

// `t` averaged over f x f blocks (foreground cells only; a block with one
// is foreground), cells f times as large. f = 1: t itself.
HeightField block_average(const HeightField& t, int f)
{
    if (f == 1)
        return t;
    const int cr = (t.rows() + f - 1) / f, cc = (t.cols() + f - 1) / f;
    HeightField out(cr, cc, t.pixel() * f, 0.0f);
    std::vector<int> count(static_cast<std::size_t>(cr) * cc, 0);
    // A block row per thread: each sum is taken in the same order as serially.
#pragma omp parallel for schedule(dynamic, 4)
    for (int br = 0; br < cr; ++br) {
        for (int r = br * f; r < std::min(t.rows(), br * f + f); ++r)
            for (int c = 0; c < t.cols(); ++c)
                if (t.foreground(r, c)) {
                    out.at(br, c / f) += t.at(r, c);
                    ++count[static_cast<std::size_t>(br) * cc + c / f];
                }
        for (int c = 0; c < cc; ++c) {
            const int k = count[static_cast<std::size_t>(br) * cc + c];
            out.set_foreground(br, c, k > 0);
            out.at(br, c) = k > 0 ? out.at(br, c) / static_cast<float>(k) : 0.0f;
        }
    }
    return out;
}

// Per foreground cell: how far `opened` (the tool's opening of `t`) stands
// above t, as min(1, gap / (4 tol)); and the fraction of the foreground with
// gap > tol.
double unfollowed(const HeightField& t, const HeightField& opened, double tol,
                  std::vector<float>* share)
{
    long long fg = 0, off = 0;
    if (share)
        share->assign(t.size(), 0.0f);
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(t.size());
#pragma omp parallel for schedule(static) reduction(+ : fg, off)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        if (!t.mask()[k])
            continue;
        const double gap = opened.heights()[k] - t.heights()[k];
        ++fg;
        off += gap > tol;
        if (share)
            (*share)[k] = static_cast<float>(std::min(1.0, gap / (4.0 * tol)));
    }
    return fg ? static_cast<double>(off) / static_cast<double>(fg) : 0.0;
}

void check(const ToolAwareOptions& o)
{
    const auto bad = [](const char* key, const char* problem) { throw InputError(key, problem); };
    if (!(o.tolerance_mm > 0))
        bad("tolerance", "must be > 0 mm");
    if (!(o.fine_boost >= 0))
        bad("fine_boost", "must be >= 0");
    if (!(o.detail_scale > 0))
        bad("detail_scale", "must be > 0 tool radii");
    if (!(o.damping > 0 && o.damping <= 1))
        bad("damping", "must be in (0, 1]");
    if (o.passes < 0)
        bad("passes", "must be >= 0");
}

} // namespace

HeightField tool_aware_relief(const HeightField& source, const relief::ReliefParams& params,
                              const tool::Cutter& cutter, const ToolAwareOptions& options,
                              const Progress& progress, ToolAwareStats* stats)
{
    check(options);
    ToolAwareStats s;
    const HeightField ordinary =
        relief::compress(source, params, progress.part(0.0, 0.4), &s.relief);
    const int rows = ordinary.rows(), cols = ordinary.cols();
    const Mask mask = mask_of(ordinary);
    const std::size_t n = ordinary.size();
    const std::vector<float>& r = ordinary.heights();
    const double tol = options.tolerance_mm;

    // The passes below only steer w, a field smooth at the tool's scale, so
    // they look at the relief on cells of about a tenth of the tool's radius
    // (at 0.05 mm cells and a 3.175 mm ball: 3 x 3 blocks, 1/27 of the
    // opening's work); only the final opening is on the relief's own cells.
    const int f = std::max(1, static_cast<int>(cutter.radius() / ordinary.pixel() / 8.0));
    const int cr = (rows + f - 1) / f, cc = (cols + f - 1) / f;

    // Step 2: boost the fine band by the share the tool cannot follow.
    {
        const HeightField coarse = block_average(ordinary, f);
        s.unfollowed_before = unfollowed(coarse, morph::opening(coarse, cutter), tol, nullptr);
    }
    s.boost = 1.0 + options.fine_boost * s.unfollowed_before;
    std::vector<float> boosted(r.begin(), r.end());
    if (s.boost > 1.0) {
        std::vector<float> fine_low(r.begin(), r.end());
        std::span<float> fields[] = {fine_low};
        relief::masked_blur(fields, mask, rows, cols, std::max(0.5, s.relief.sigma1_px));
#pragma omp parallel for schedule(static)
        for (std::size_t k = 0; k < n; ++k)
            if (mask[k])
                boosted[k] += static_cast<float>((s.boost - 1.0) * (r[k] - fine_low[k]));
    }
    progress.update("relief: tool-aware", 0.45);

    // Step 3: the detail the tool cannot follow is made shallower.
    const double scale_px = options.detail_scale * cutter.radius() / ordinary.pixel();
    const std::vector<float> base = smooth(boosted, mask, rows, cols, scale_px);
    std::vector<float> w(n, 1.0f), w_coarse(static_cast<std::size_t>(cr) * cc, 1.0f);
    HeightField t = ordinary;
    const auto compose = [&] {
        float* out = t.heights().data();
#pragma omp parallel for schedule(static)
        for (std::size_t k = 0; k < n; ++k)
            out[k] = mask[k] ? base[k] + w[k] * (boosted[k] - base[k]) : 0.0f;
    };
    compose();
    std::vector<float> share;
    for (int pass = 0; pass < options.passes; ++pass) {
        const HeightField coarse = block_average(t, f);
        if (unfollowed(coarse, morph::opening(coarse, cutter), tol, &share) == 0.0)
            break;
        const Mask coarse_mask = mask_of(coarse);
        const std::vector<float> spread = smooth(share, coarse_mask, cr, cc, 0.5 * scale_px / f);
        for (std::size_t k = 0; k < w_coarse.size(); ++k)
            if (coarse_mask[k])
                w_coarse[k] *=
                    static_cast<float>(1.0 - options.damping * std::min(1.0f, spread[k]));
#pragma omp parallel for schedule(dynamic, 8)
        for (int row = 0; row < rows; ++row)
            for (int c = 0; c < cols; ++c)
                w[static_cast<std::size_t>(row) * cols + c] =
                    static_cast<float>(at_fine(w_coarse, cr, cc, f, row, c));
        compose();
        progress.update("relief: tool-aware", 0.45 + 0.45 * (pass + 1) / options.passes);
    }

    // Step 4: the ordinary relief's depth. Shallower detail made T shallower;
    // the base alone is stretched back (about its lowest point), because it
    // is smooth at the tool's scale and stretching it adds no curvature the
    // tool cannot follow (stretching all of T did: the cut then filled more).
    float lowest_base = std::numeric_limits<float>::infinity();
#pragma omp parallel for schedule(static) reduction(min : lowest_base)
    for (std::size_t k = 0; k < n; ++k)
        if (mask[k])
            lowest_base = std::min(lowest_base, base[k]);
    const bool any = lowest_base < std::numeric_limits<float>::infinity();
    const float base_min = any ? lowest_base : 0.0f;
    // (Up to 14 rounds over every cell: on all threads, the range with them.)
    const auto stretched_range = [&](double stretch) {
        float* out = t.heights().data();
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
#pragma omp parallel for schedule(static) reduction(min : lo) reduction(max : hi)
        for (std::size_t k = 0; k < n; ++k)
            if (mask[k]) {
                out[k] = static_cast<float>(base_min + (base[k] - base_min) * stretch +
                                            w[k] * (boosted[k] - base[k]));
                lo = std::min(lo, out[k]);
                hi = std::max(hi, out[k]);
            }
        return lo > hi ? 0.0 : static_cast<double>(hi - lo); // Range::span
    };
    // The range grows about linearly with the stretch: secant steps.
    const double want = s.relief.output_range;
    double s0 = 1.0, f0 = stretched_range(s0) - want;
    double s1 = 1.1, f1 = stretched_range(s1) - want;
    for (int step = 0; step < 12 && any && std::fabs(f1) > 1e-5 * want && f1 != f0; ++step) {
        const double next = std::max(0.0, s1 - f1 * (s1 - s0) / (f1 - f0));
        s0 = s1, f0 = f1;
        s1 = next, f1 = stretched_range(s1) - want;
    }
    // What is left (nothing, unless the base is flat) by a plain scale.
    const HeightField::Range range = t.foreground_range();
    if (range.span() > 0)
#pragma omp parallel for schedule(static)
        for (std::size_t k = 0; k < n; ++k)
            if (mask[k])
                t.heights()[k] = static_cast<float>(range.min + (t.heights()[k] - range.min) *
                                                                    want / range.span());
    const float lowest = t.foreground_range().min;
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k)
        if (mask[k])
            t.heights()[k] -= lowest;
    HeightField out = morph::opening(t, cutter);
    s.unfollowed_after = unfollowed(t, out, tol, nullptr);
    out.clear_background(0.0f);
    progress.done("relief: tool-aware");
    if (stats)
        *stats = s;
    return out;
}

} // namespace basso::design
