// XY arcs and G5 splines on contour passes: every fitted piece, sampled
// densely, keeps the exact drop-cutter at most 10 % of the tolerance above
// the waterline's Z and stays within the tolerance of the polyline it
// replaces; on smooth bumps the fitting really produces arcs and splines.
#include "toolpath_fixtures.hpp"

#include "basso/toolpath/contour.hpp"
#include "basso/toolpath/fit.hpp"
#include "basso/toolpath/plan.hpp"

#include <catch2/catch.hpp>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// A few random Gaussian bumps (plus a tilt), machine Z (top at 0).
HeightField bumps(int n, double pixel, std::uint32_t seed)
{
    HeightField f(n, n, pixel, 0.0f);
    f.set_pixel_known(true);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    struct Bump {
        double x, y, s, h;
    };
    std::vector<Bump> b;
    const double w = f.width_mm();
    for (int k = 0; k < 4; ++k)
        b.push_back({w * (0.2 + 0.6 * u(rng)), w * (0.2 + 0.6 * u(rng)), w * (0.08 + 0.15 * u(rng)),
                     0.8 + 2.0 * u(rng)});
    const double tilt = 0.05 * u(rng);
    float top = -1e30f;
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            double z = tilt * f.x_of(c);
            for (const Bump& q : b) {
                const double d2 =
                    (f.x_of(c) - q.x) * (f.x_of(c) - q.x) + (f.y_of(r) - q.y) * (f.y_of(r) - q.y);
                z += q.h * std::exp(-d2 / (q.s * q.s));
            }
            f.at(r, c) = static_cast<float>(z);
            top = std::max(top, f.at(r, c));
        }
    for (float& v : f.heights())
        v -= top;
    return f;
}

struct Counts {
    std::size_t lines = 0, arcs = 0, splines = 0, points = 0;
};

/// Samples move `m` from `at` every `step` mm or finer (arcs on their
/// circle, splines by their Bezier), calling visit(point).
template <typename F> void sample_move(const Vec3& at, const Move& m, double step, F visit)
{
    if (const auto* s = std::get_if<Spline>(&m)) {
        double len = 0;
        Vec3 prev = at;
        for (int k = 1; k <= 64; ++k) {
            const Vec3 q = bezier_point(curve(at, *s), k / 64.0);
            len += std::hypot(q.x - prev.x, q.y - prev.y);
            prev = q;
        }
        const int n = std::max(8, static_cast<int>(std::ceil(len / step)));
        for (int k = 0; k <= n; ++k)
            visit(bezier_point(curve(at, *s), static_cast<double>(k) / n));
        return;
    }
    FittedPass one;
    one.start = at;
    one.moves.push_back(m);
    test::sample_pass(one, step, visit);
}

/// Checks every fitted pass against the exact drop-cutter and the polyline.
Counts check_fitted(const std::vector<Pass>& passes, const FitParams& fit, const DropCutter& exact,
                    double tol)
{
    Counts n;
    double worst_gouge = -1e9, worst_dist = 0;
    for (const Pass& pass : passes) {
        const FittedPass f = fit_pass(pass, fit);
        REQUIRE(f.start == pass.points.front());
        REQUIRE(f.end() == pass.points.back());
        n.points += pass.points.size();
        Vec3 at = f.start;
        std::size_t i = 0; // index of `at` in the points
        for (const Move& m : f.moves) {
            const Vec3 end = *motion_end(m);
            std::size_t k = i + 1;
            while (k < pass.points.size() && !(pass.points[k] == end))
                ++k;
            REQUIRE(k < pass.points.size()); // every move ends on an input point, in order
            n.lines += std::holds_alternative<Line>(m);
            n.arcs += std::holds_alternative<Arc>(m);
            n.splines += std::holds_alternative<Spline>(m);
            sample_move(at, m, 0.004, [&](const Vec3& p) {
                // The move's own Z at p: pieces at one Z are flat; a line between
                // lifted points is straight in Z.
                worst_gouge = std::max(worst_gouge, exact.at(p.x, p.y) - p.z);
                if (std::holds_alternative<Line>(m))
                    return;
                double d = 1e9;
                for (std::size_t j = i; j < k; ++j) {
                    const Vec3 &a = pass.points[j], &b = pass.points[j + 1];
                    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
                    const double t =
                        l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0)
                               : 0.0;
                    d = std::min(d, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
                }
                worst_dist = std::max(worst_dist, d);
            });
            at = end;
            i = k;
        }
    }
    INFO("worst gouge " << worst_gouge << " worst distance " << worst_dist);
    CHECK(worst_gouge <= 0.1 * tol);
    CHECK(worst_dist <= tol);
    return n;
}

} // namespace

TEST_CASE("fitted contour curves stay clear of the exact drop-cutter and near the polyline")
{
    const tool::Cutter cutter =
        GENERATE(tool::Cutter::ball(2.0), tool::Cutter::bull(2.0, 0.5), tool::Cutter::flat(1.5));
    const bool splines = GENERATE(false, true);
    const std::uint32_t seed = GENERATE(1u, 2u);
    INFO(cutter.spec() << " splines " << splines << " seed " << seed);
    const HeightField relief = bumps(48, 0.25, seed);
    const double tol = 0.01;
    // As plan_mill does: a 1 um rim margin for generation and fitting, the
    // exact drop-cutter for the check.
    const DropCutter drop(relief, cutter, 0.001), exact(relief, cutter);
    const Boundary boundary(relief, BoundaryParams{});
    ContourParams c;
    c.z_step_mm = 0.4;
    c.tolerance_mm = tol;
    c.level_margin_mm = 0.001 + 0.05 * tol;
    const std::vector<Pass> passes = contour_passes(drop, boundary, c);
    REQUIRE(passes.size() > 5);
    FitParams fit = fit_params(tol);
    fit.drop = &drop;
    fit.splines = splines;
    const Counts n = check_fitted(passes, fit, exact, tol);
    INFO("points " << n.points << " lines " << n.lines << " arcs " << n.arcs << " splines "
                   << n.splines);
    CHECK(n.arcs + n.splines > 0);
    CHECK(n.lines + n.arcs + n.splines < n.points / 3); // the fit really merges points
}

TEST_CASE("a smooth bump's waterlines become arcs, and G5 splines where the post allows them")
{
    // One elliptic bump: its contours are smooth ovals. The tolerance is
    // coarser than the ripple (~0.01 mm in XY at 0.2 mm cells) that the
    // cell-centre model puts on every level curve, so long curves fit.
    HeightField relief(60, 60, 0.2, 0.0f);
    relief.set_pixel_known(true);
    for (int r = 0; r < 60; ++r)
        for (int c = 0; c < 60; ++c) {
            const double dx = relief.x_of(c) - 6.0, dy = relief.y_of(r) - 6.0;
            relief.at(r, c) =
                static_cast<float>(3.0 * std::exp(-(dx * dx + 2.5 * dy * dy) / 9.0) - 3.0);
        }
    const tool::Cutter cutter = GENERATE(tool::Cutter::ball(3.0), tool::Cutter::flat(2.0));
    const double tol = 0.04;
    const DropCutter drop(relief, cutter, 0.001), exact(relief, cutter);
    const Boundary boundary(relief, BoundaryParams{});
    ContourParams c;
    c.z_step_mm = 0.5;
    c.tolerance_mm = tol;
    c.level_margin_mm = 0.001 + 0.05 * tol;
    c.level_margin_mm = 0.001 + 0.05 * tol;
    const std::vector<Pass> passes = contour_passes(drop, boundary, c);
    REQUIRE(!passes.empty());
    FitParams fit = fit_params(tol);
    fit.drop = &drop;
    const Counts arcs_only = check_fitted(passes, fit, exact, tol);
    INFO("arcs only: lines " << arcs_only.lines << " arcs " << arcs_only.arcs);
    CHECK(arcs_only.arcs > passes.size());
    CHECK(arcs_only.splines == 0);
    CHECK(arcs_only.arcs > arcs_only.lines);
    fit.splines = true;
    const Counts with_splines = check_fitted(passes, fit, exact, tol);
    INFO("with splines: lines " << with_splines.lines << " arcs " << with_splines.arcs
                                << " splines " << with_splines.splines);
    CHECK(with_splines.splines > 0);
    // Without a drop-cutter to verify against, contours stay lines.
    fit.drop = nullptr;
    const Counts unverified = check_fitted(passes, fit, exact, tol);
    CHECK(unverified.arcs + unverified.splines == 0);
}
