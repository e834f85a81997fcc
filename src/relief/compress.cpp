#include "basso/relief/compress.hpp"

#include "basso/core/error.hpp"
#include "basso/relief/field_ops.hpp"
#include "basso/relief/filters.hpp"
#include "basso/relief/poisson_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <vector>

namespace basso::relief {

namespace {

std::string number(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

void require(bool ok, const char* option, const std::string& problem, double value)
{
    if (!ok)
        throw InputError(option, problem + ", got " + number(value));
}

/// The grid the filters work on: heights with background 0, the foreground
/// mask (input mask and finite), and what the finish needs.
struct Prepared {
    int rows = 0, cols = 0;
    std::vector<std::uint8_t> fg;
    std::size_t fg_count = 0;
    double lo = 0.0, hi = 0.0; // input foreground range
    double extent_px = 0.0;    // longer side of the foreground bounding box
};

Prepared prepare(const HeightField& input, std::vector<float>& heights)
{
    Prepared p{input.rows(), input.cols(), {}, 0, 0.0, 0.0, 0.0};
    const std::size_t n = input.size();
    p.fg.assign(n, 0);
    heights.assign(n, 0.0f);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    int r0 = p.rows, r1 = -1, c0 = p.cols, c1 = -1;
    for (int r = 0; r < p.rows; ++r)
        for (int c = 0; c < p.cols; ++c) {
            const std::size_t k = input.index(r, c);
            const float h = input.heights()[k];
            if (!input.mask()[k] || !std::isfinite(h))
                continue;
            p.fg[k] = 1;
            heights[k] = h;
            ++p.fg_count;
            lo = std::min(lo, double(h));
            hi = std::max(hi, double(h));
            r0 = std::min(r0, r), r1 = std::max(r1, r), c0 = std::min(c0, c), c1 = std::max(c1, c);
        }
    if (p.fg_count == 0)
        throw InputError("input", "has no foreground (every pixel is background)");
    p.lo = lo, p.hi = hi;
    p.extent_px = std::max(r1 - r0 + 1, c1 - c0 + 1);
    return p;
}

double default_alpha(Method m)
{
    return m == Method::laplacian ? 100.0 : 6.0;
}

/// Everything the filters share: the resolved parameters.
struct Resolved {
    double alpha = 6.0, sigma1 = 4.0, sigma2 = 1.0;
};

Resolved resolve(const ReliefParams& params, const Prepared& p)
{
    const double scale =
        params.sigma_reference_px > 0.0 ? p.extent_px / params.sigma_reference_px : 1.0;
    return Resolved{params.alpha.value_or(default_alpha(params.method)), params.sigma1 * scale,
                    params.sigma2 * scale};
}

/// C = valid & (|x| <= tau) & (|y| <= tau); values outside C are zeroed.
std::vector<std::uint8_t> threshold(std::span<float> x, std::span<float> y,
                                    std::span<const std::uint8_t> valid, double tau)
{
    std::vector<std::uint8_t> c(valid.size());
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(valid.size());
#pragma omp parallel for schedule(dynamic, 1 << 15)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const bool keep =
            valid[k] && std::fabs(x[k]) <= tau && (y.empty() || std::fabs(y[k]) <= tau);
        c[k] = keep ? 1 : 0;
        if (!keep) {
            x[k] = 0.0f;
            if (!y.empty())
                y[k] = 0.0f;
        }
    }
    return c;
}

/// Seconds since the last call (the first call starts the clock).
class StageClock {
public:
    double lap()
    {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - m_last).count();
        m_last = now;
        return s;
    }

private:
    std::chrono::steady_clock::time_point m_last = std::chrono::steady_clock::now();
};

std::size_t count(const std::vector<std::uint8_t>& m)
{
    return static_cast<std::size_t>(std::count(m.begin(), m.end(), std::uint8_t(1)));
}

/// Gradient method, steps 1-6: returns div J.
std::vector<float> gradient_rhs(const std::vector<float>& h, const Prepared& p,
                                const ReliefParams& params, const Resolved& res, ReliefStats& stats,
                                const Progress& progress)
{
    const std::size_t n = h.size();
    std::vector<float> gx(n), gy(n);
    forward_gradient(h, p.fg, p.rows, p.cols, gx, gy);
    // Pixels whose both faces lie inside the foreground: silhouette jumps excluded.
    std::vector<std::uint8_t> valid(n);
#pragma omp parallel for schedule(dynamic, 8)
    for (int r = 0; r < p.rows; ++r)
        for (int c = 0; c < p.cols; ++c) {
            const std::size_t k = static_cast<std::size_t>(r) * p.cols + c;
            valid[k] =
                p.fg[k] && c + 1 < p.cols && p.fg[k + 1] && r + 1 < p.rows && p.fg[k + p.cols];
        }
    const std::span<const float> both[2] = {gx, gy};
    stats.tau = params.tau ? *params.tau : auto_tau(both, valid);
    const std::vector<std::uint8_t> c = threshold(gx, gy, valid, stats.tau);
    stats.masked_fraction = 1.0 - double(count(c)) / double(p.fg_count);
    progress.update("relief: filter", 0.2);
    attenuate(gx, c, params.b, params.a_frac);
    attenuate(gy, c, params.b, params.a_frac);
    progress.update("relief: filter", 0.3);
    const std::span<float> fields[2] = {gx, gy};
    unsharp_mask(fields, c, p.rows, p.cols, res.sigma1, res.sigma2, res.alpha);
    progress.update("relief: filter", 0.9);
    std::vector<float> div(n);
    backward_divergence(gx, gy, p.rows, p.cols, div);
    return div;
}

/// Laplacian method: returns the filtered Laplacian ΔJ.
std::vector<float> laplacian_rhs(const std::vector<float>& h, const Prepared& p,
                                 const ReliefParams& params, const Resolved& res,
                                 ReliefStats& stats, const Progress& progress)
{
    const std::size_t n = h.size();
    std::vector<float> lap(n);
    laplacian_5pt(h, p.fg, p.rows, p.cols, lap);
    std::vector<std::uint8_t> valid(n);
#pragma omp parallel for schedule(dynamic, 8)
    for (int r = 1; r < p.rows - 1; ++r)
        for (int c = 1; c < p.cols - 1; ++c) {
            const std::size_t k = static_cast<std::size_t>(r) * p.cols + c;
            valid[k] =
                p.fg[k] && p.fg[k - 1] && p.fg[k + 1] && p.fg[k - p.cols] && p.fg[k + p.cols];
        }
    const std::span<const float> one[1] = {lap};
    stats.tau = params.tau ? *params.tau : auto_tau(one, valid);
    const std::vector<std::uint8_t> c = threshold(lap, {}, valid, stats.tau);
    stats.masked_fraction = 1.0 - double(count(c)) / double(p.fg_count);
    attenuate(lap, c, params.b, params.a_frac);
    progress.update("relief: filter", 0.3);
    const std::span<float> fields[1] = {lap};
    unsharp_mask(fields, c, p.rows, p.cols, res.sigma1, 0.0, res.alpha);
    return lap;
}

/// Step 8: foreground minimum 0, range `target`, background exactly 0.
HeightField finish(const HeightField& input, const std::vector<float>& u, const Prepared& p,
                   double target, ReliefStats& stats)
{
    HeightField out(p.rows, p.cols, input.pixel(), 0.0f);
    out.set_pixel_known(input.pixel_known());
    out.mask().assign(p.fg.begin(), p.fg.end());
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t k = 0; k < u.size(); ++k)
        if (p.fg[k])
            lo = std::min(lo, double(u[k])), hi = std::max(hi, double(u[k]));
    const double span = hi - lo;
    const double scale =
        span > 1e-12 * std::max(std::fabs(hi), std::fabs(lo)) && span > 0.0 ? target / span : 0.0;
    std::vector<float>& o = out.heights();
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(u.size());
#pragma omp parallel for schedule(dynamic, 1 << 15)
    for (std::ptrdiff_t k = 0; k < n; ++k)
        o[k] = p.fg[k] ? static_cast<float>((u[k] - lo) * scale) : 0.0f;
    const HeightField::Range range = out.foreground_range();
    stats.output_range = range.span();
    stats.achieved_ratio = stats.input_range > 0.0 ? stats.output_range / stats.input_range : 0.0;
    return out;
}

} // namespace

Method parse_method(const std::string& name)
{
    if (name == "gradient")
        return Method::gradient;
    if (name == "laplacian")
        return Method::laplacian;
    if (name == "linear")
        return Method::linear;
    throw InputError("method", "unknown method '" + name + "' (gradient, laplacian, linear)");
}

const char* method_name(Method method) noexcept
{
    switch (method) {
    case Method::gradient:
        return "gradient";
    case Method::laplacian:
        return "laplacian";
    case Method::linear:
        return "linear";
    }
    return "gradient";
}

double estimated_peak_bytes(double cells, Method method)
{
    // The gradient methods' base includes their multigrid's coarse levels.
    return method == Method::linear ? cells * 16.0 + 10e6 : cells * 64.0 + 20e6;
}

void validate(const ReliefParams& params)
{
    if (params.ratio && params.depth_mm)
        throw InputError("ratio", "give either a ratio or a depth, not both");
    if (params.ratio)
        require(*params.ratio > 0.0 && *params.ratio <= 1.0, "ratio", "must be in (0, 1]",
                *params.ratio);
    if (params.depth_mm)
        require(std::isfinite(*params.depth_mm) && *params.depth_mm > 0.0, "depth",
                "must be a positive depth in mm", *params.depth_mm);
    if (params.tau)
        require(*params.tau > 0.0, "tau", "must be > 0 (inf = no threshold)", *params.tau);
    if (params.alpha)
        require(std::isfinite(*params.alpha) && *params.alpha > 0.0, "alpha", "must be > 0",
                *params.alpha);
    require(std::isfinite(params.sigma1) && params.sigma1 > 0.0, "sigma1", "must be > 0",
            params.sigma1);
    require(std::isfinite(params.sigma2) && params.sigma2 >= 0.0, "sigma2",
            "must be >= 0 (0 disables it)", params.sigma2);
    require(params.b > 0.0 && params.b <= 1.0, "b", "must be in (0, 1]", params.b);
    require(std::isfinite(params.a_frac) && params.a_frac > 0.0, "a frac", "must be > 0",
            params.a_frac);
    require(std::isfinite(params.sigma_reference_px) && params.sigma_reference_px >= 0.0,
            "sigma_reference_px", "must be >= 0", params.sigma_reference_px);
    require(params.solver_tolerance > 0.0 && params.solver_tolerance < 1.0, "solver_tolerance",
            "must be in (0, 1)", params.solver_tolerance);
}

HeightField compress(const HeightField& input, const ReliefParams& params, const Progress& progress,
                     ReliefStats* stats_out)
{
    validate(params);
    ReliefStats stats;
    StageClock clock;
    std::vector<float> rhs;
    Prepared p;
    {
        std::vector<float> h;
        p = prepare(input, h);
        stats.seconds_prepare = clock.lap();
        stats.input_range = p.hi - p.lo;
        if (params.method == Method::linear) {
            rhs = std::move(h); // finish() rescales the heights themselves
        } else {
            const Resolved res = resolve(params, p);
            stats.alpha = res.alpha, stats.sigma1_px = res.sigma1, stats.sigma2_px = res.sigma2;
            progress.update("relief: filter", 0.0);
            rhs = params.method == Method::gradient
                      ? gradient_rhs(h, p, params, res, stats, progress)
                      : laplacian_rhs(h, p, params, res, stats, progress);
            progress.done("relief: filter");
        }
    }
    stats.seconds_filter = clock.lap();
    std::vector<float> u;
    if (params.method == Method::linear) {
        u = std::move(rhs);
    } else {
        SolverOptions options;
        options.tolerance = params.solver_tolerance;
        const PoissonSolver solver(std::vector<std::uint8_t>(p.fg.begin(), p.fg.end()), p.rows,
                                   p.cols, options);
        u.assign(rhs.size(), 0.0f);
        stats.seconds_setup = clock.lap();
        const SolveReport report =
            solver.solve(std::span<const float>(rhs), std::span<float>(u), progress);
        stats.seconds_solve = clock.lap();
        stats.solver_iterations = report.iterations;
        stats.solver_residual = report.relative_residual;
        rhs = {};
    }
    const double target =
        params.depth_mm ? *params.depth_mm : params.ratio.value_or(0.02) * stats.input_range;
    HeightField out = finish(input, u, p, target, stats);
    stats.seconds_finish = clock.lap();
    if (stats_out)
        *stats_out = stats;
    return out;
}

} // namespace basso::relief
