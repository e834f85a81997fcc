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

// A field given per f x f block (cr x cc blocks, row-major) at the fine
// cells, interpolated bilinearly between block centres (block i's centre is
// at fine coordinate (i + 0.5) f - 0.5; clamped at the edges; with f = 1 the
// field itself). The columns' corners and weights are taken once per
// sampler, a row's once per row: the loops over millions of fine cells do
// only the interpolation.
class FineSampler {
public:
    FineSampler(int cr, int cc, int f, int cols) : m_cr(cr), m_cc(cc), m_f(f)
    {
        m_c0.resize(static_cast<std::size_t>(cols));
        m_c1.resize(m_c0.size());
        m_fx.resize(m_c0.size());
        for (int c = 0; c < cols; ++c) {
            const double x = std::clamp((c + 0.5) / f - 0.5, 0.0, cc - 1.0);
            const int c0 = std::min(static_cast<int>(x), cc - 1);
            m_c0[static_cast<std::size_t>(c)] = c0;
            m_c1[static_cast<std::size_t>(c)] = std::min(c0 + 1, cc - 1);
            m_fx[static_cast<std::size_t>(c)] = x - c0;
        }
    }

    /// Fine row r's coarse rows and weight.
    struct Row {
        int r0, r1;
        double fy;
    };
    Row row(int r) const
    {
        const double y = std::clamp((r + 0.5) / m_f - 0.5, 0.0, m_cr - 1.0);
        const int r0 = std::min(static_cast<int>(y), m_cr - 1);
        return {r0, std::min(r0 + 1, m_cr - 1), y - r0};
    }

    /// g (cr x cc) at fine cell (row, c).
    double at(const std::vector<float>& g, const Row& row, int c) const
    {
        const std::size_t k = static_cast<std::size_t>(c);
        const int c0 = m_c0[k], c1 = m_c1[k];
        const double fx = m_fx[k], fy = row.fy;
        const auto v = [&](int i, int j) { return g[static_cast<std::size_t>(i) * m_cc + j]; };
        return (1 - fy) * ((1 - fx) * v(row.r0, c0) + fx * v(row.r0, c1)) +
               fy * ((1 - fx) * v(row.r1, c0) + fx * v(row.r1, c1));
    }

private:
    int m_cr, m_cc, m_f;
    std::vector<int> m_c0, m_c1;
    std::vector<double> m_fx;
};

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
            for (int bc = 0; bc < cc; ++bc) { // block by block: no division per cell
                float sum = num[at(br, bc)], n = den[at(br, bc)];
                for (int c = bc * f; c < std::min(cols, bc * f + f); ++c) {
                    const std::size_t k = static_cast<std::size_t>(r) * cols + c;
                    if (mask[k]) {
                        sum += v[k];
                        n += 1.0f;
                    }
                }
                num[at(br, bc)] = sum;
                den[at(br, bc)] = n;
            }
    const Mask everywhere(num.size(), 1);
    std::span<float> fields[] = {num, den};
    relief::masked_blur(fields, everywhere, cr, cc, sigma / f);

    std::vector<float> out(v.size(), 0.0f);
    const FineSampler fine(cr, cc, f, cols);
#pragma omp parallel for schedule(dynamic, 8)
    for (int r = 0; r < rows; ++r) {
        const FineSampler::Row row = fine.row(r);
        for (int c = 0; c < cols; ++c) {
            const std::size_t k = static_cast<std::size_t>(r) * cols + c;
            if (!mask[k])
                continue;
            const double d = fine.at(den, row, c);
            out[k] = d > 1e-9 ? static_cast<float>(fine.at(num, row, c) / d) : v[k];
        }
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
            for (int bc = 0; bc < cc; ++bc) { // block by block: no division per cell
                float sum = out.at(br, bc);
                int& n = count[static_cast<std::size_t>(br) * cc + bc];
                for (int c = bc * f; c < std::min(t.cols(), bc * f + f); ++c)
                    if (t.foreground(r, c)) {
                        sum += t.at(r, c);
                        ++n;
                    }
                out.at(br, bc) = sum;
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
    const FineSampler fine(cr, cc, f, cols);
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
        for (int row = 0; row < rows; ++row) {
            const FineSampler::Row at = fine.row(row);
            for (int c = 0; c < cols; ++c)
                w[static_cast<std::size_t>(row) * cols + c] =
                    static_cast<float>(fine.at(w_coarse, at, c));
        }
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
    // Up to 14 rounds over every cell (on all threads): each finds the range
    // only; the heights are written once, for the stretch found.
    const auto stretched = [&](double stretch, std::size_t k) {
        return static_cast<float>(base_min + (base[k] - base_min) * stretch +
                                  w[k] * (boosted[k] - base[k]));
    };
    const auto stretched_range = [&](double stretch, bool write) {
        float* out = t.heights().data();
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
#pragma omp parallel for schedule(static) reduction(min : lo) reduction(max : hi)
        for (std::size_t k = 0; k < n; ++k)
            if (mask[k]) {
                const float z = stretched(stretch, k);
                if (write)
                    out[k] = z;
                lo = std::min(lo, z);
                hi = std::max(hi, z);
            }
        return lo > hi ? HeightField::Range{} : HeightField::Range{lo, hi}; // foreground_range
    };
    // The range grows about linearly with the stretch: secant steps.
    const double want = s.relief.output_range;
    double s0 = 1.0, f0 = stretched_range(s0, false).span() - want;
    double s1 = 1.1, f1 = stretched_range(s1, false).span() - want;
    for (int step = 0; step < 12 && any && std::fabs(f1) > 1e-5 * want && f1 != f0; ++step) {
        const double next = std::max(0.0, s1 - f1 * (s1 - s0) / (f1 - f0));
        s0 = s1, f0 = f1;
        s1 = next, f1 = stretched_range(s1, false).span() - want;
    }
    // What is left (nothing, unless the base is flat) by a plain scale; then
    // the lowest cell at 0 (the scale keeps range.min the lowest: every other
    // cell maps to at least it).
    const HeightField::Range range = stretched_range(s1, true);
    const bool scale = range.span() > 0;
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k)
        if (mask[k]) {
            float& z = t.heights()[k];
            if (scale)
                z = static_cast<float>(range.min + (z - range.min) * want / range.span());
            z -= range.min;
        }
    HeightField out = morph::opening(t, cutter);
    s.unfollowed_after = unfollowed(t, out, tol, nullptr);
    out.clear_background(0.0f);
    progress.done("relief: tool-aware");
    if (stats)
        *stats = s;
    return out;
}

} // namespace basso::design
