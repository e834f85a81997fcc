// Ramped entries: a ramp descends at exactly the stated angle along the start
// of the next pass, ends on the pass start, and never passes below the CL
// surface (plus the roughing offset) by more than the passes' own budget;
// the defaults ramp roughing and flat finishing, plunge a ball nose.
#include "toolpath_fixtures.hpp"

#include "basso/core/error.hpp"
#include "basso/toolpath/contour.hpp"
#include "basso/toolpath/fit.hpp"
#include "basso/toolpath/links.hpp"
#include "basso/toolpath/plan.hpp"
#include "basso/toolpath/raster.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// Smoothed noise: random heights averaged over 5 x 5 cells, machine Z.
HeightField rough_relief(int n, double pixel, std::uint32_t seed)
{
    const HeightField noise = test::noisy_relief(n, n, pixel, 3.0f, seed);
    HeightField f(n, n, pixel, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            double sum = 0;
            int count = 0;
            for (int dr = -2; dr <= 2; ++dr)
                for (int dc = -2; dc <= 2; ++dc)
                    if (r + dr >= 0 && r + dr < n && c + dc >= 0 && c + dc < n) {
                        sum += noise.at(r + dr, c + dc);
                        ++count;
                    }
            f.at(r, c) = static_cast<float>(sum / count);
        }
    return f;
}

/// XY distance from p to the pass's path (lines and arcs sampled finely).
double distance_to_pass(const FittedPass& pass, const Vec3& p)
{
    double best = 1e9;
    Vec3 prev = pass.start;
    test::sample_pass(pass, 0.01, [&](const Vec3& q) {
        const double dx = q.x - prev.x, dy = q.y - prev.y, l2 = dx * dx + dy * dy;
        const double t =
            l2 > 0 ? std::clamp(((p.x - prev.x) * dx + (p.y - prev.y) * dy) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(p.x - prev.x - t * dx, p.y - prev.y - t * dy));
        prev = q;
    });
    return best;
}

double path_length(const FittedPass& pass)
{
    double len = 0;
    Vec3 prev = pass.start;
    test::sample_pass(pass, 0.01, [&](const Vec3& q) {
        len += std::hypot(q.x - prev.x, q.y - prev.y);
        prev = q;
    });
    return len;
}

/// Checks one ramp; returns false when there is none.
bool check_ramp(const std::vector<Vec3>& ramp, const FittedPass& pass, const DropCutter& exact,
                const LinkParams& p, double top)
{
    if (ramp.empty())
        return false;
    REQUIRE(ramp.size() >= 2);
    CHECK(ramp.front().z == Approx(top).margin(1e-9));
    CHECK(ramp.back() == pass.start);
    const double slope = std::tan(p.ramp_deg * std::numbers::pi / 180.0);
    double worst = -1e9, off_path = 0;
    for (std::size_t k = 1; k < ramp.size(); ++k) {
        const Vec3 &a = ramp[k - 1], &b = ramp[k];
        const double run = std::hypot(b.x - a.x, b.y - a.y);
        CHECK(b.z <= a.z + 1e-12); // always down
        CHECK(a.z - b.z == Approx(slope * run).margin(1e-9));
        off_path = std::max(off_path, distance_to_pass(pass, b));
        const int n = std::max(1, static_cast<int>(std::ceil(run / 0.01)));
        for (int j = 0; j <= n; ++j) {
            const double t = static_cast<double>(j) / n;
            const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
            worst = std::max(worst, exact.at(x, y) + p.offset_mm - (a.z + t * (b.z - a.z)));
        }
    }
    CHECK(worst <= p.below_mm + 1e-9);
    CHECK(off_path <= 1e-3); // along the pass itself (arcs as 0.05 rad chords)
    return true;
}

} // namespace

TEST_CASE("ramps descend at the stated angle along the pass onto its start, above the CL surface")
{
    const tool::Cutter cutter = GENERATE(tool::Cutter::ball(2.0), tool::Cutter::flat(3.0));
    const double angle = GENERATE(3.0, 5.0, 15.0);
    const std::uint32_t seed = GENERATE(4u, 5u);
    INFO(cutter.spec() << " angle " << angle << " seed " << seed);
    const HeightField relief = rough_relief(50, 0.25, seed);
    const DropCutter drop(relief, cutter, 0.001), exact(relief, cutter);
    const Boundary boundary(relief, BoundaryParams{});
    LinkParams p;
    p.ramp_deg = angle;
    p.below_mm = 0.0007;
    // Contour passes (flat, a ramp always fits when the pass is long enough)
    // and raster passes (climbing: some ramps are impossible, those plunge).
    ContourParams c;
    c.z_step_mm = 0.6;
    FitParams fit = fit_params(0.01);
    fit.drop = &drop;
    std::vector<FittedPass> contours, rasters;
    for (const Pass& pass : contour_passes(drop, boundary, c))
        contours.push_back(fit_pass(pass, fit));
    RasterParams r;
    r.stepover_mm = 1.5;
    r.profile = profile_params(0.01, 0.25);
    for (const Pass& pass : raster_passes(drop, boundary, r))
        rasters.push_back(fit_pass(pass, fit_params(0.01)));
    int ramps = 0, plunges = 0, contour_plunges = 0;
    for (const auto* set : {&contours, &rasters})
        for (const FittedPass& pass : *set) {
            const std::vector<Vec3> ramp = ramp_entry(drop, pass, 0.5, p);
            const bool ramped = check_ramp(ramp, pass, exact, p, 0.5);
            (ramped ? ramps : plunges) += 1;
            contour_plunges += !ramped && set == &contours;
            // A flat contour at least a tool diameter long always has room.
            if (set == &contours && path_length(pass) >= cutter.diameter())
                CHECK(ramped);
        }
    INFO("ramps " << ramps << " plunges " << plunges << " of them contours " << contour_plunges
                  << " of " << contours.size());
    CHECK(ramps > 0);
    // A roughing offset: the ramp clears drop-cutter + allowance.
    p.offset_mm = 0.3;
    for (const FittedPass& pass : contours)
        check_ramp(ramp_entry(drop, pass, 0.5, p), pass, exact, p, 0.5);
    // 0 degrees: always plunge.
    p.ramp_deg = 0.0;
    for (const FittedPass& pass : contours)
        CHECK(ramp_entry(drop, pass, 0.5, p).empty());
}

TEST_CASE("a short pass gets a zigzag ramp, a pass shorter than half the tool a plunge")
{
    HeightField relief(40, 40, 0.25, -3.0f);
    relief.set_pixel_known(true);
    const DropCutter drop(relief, tool::Cutter::flat(2.0));
    LinkParams p;
    p.ramp_deg = 5.0;
    FittedPass pass;
    pass.start = {3.0, 5.0, -3.0};
    pass.moves.push_back(
        Line{{6.0, 5.0, -3.0}}); // 3 mm long; the ramp needs 3.5 / tan 5 deg = 40 mm
    const std::vector<Vec3> ramp = ramp_entry(drop, pass, 0.5, p);
    REQUIRE(!ramp.empty());
    CHECK(ramp.size() > 10); // back and forth
    for (const Vec3& q : ramp) {
        CHECK(q.x >= 3.0 - 1e-9);
        CHECK(q.x <= 6.0 + 1e-9);
        CHECK(q.y == Approx(5.0));
    }
    double run = 0;
    for (std::size_t k = 1; k < ramp.size(); ++k)
        run += std::hypot(ramp[k].x - ramp[k - 1].x, ramp[k].y - ramp[k - 1].y);
    CHECK(run == Approx(3.5 / std::tan(5.0 * std::numbers::pi / 180.0)));
    pass.moves[0] = Line{{3.8, 5.0, -3.0}};
    CHECK(ramp_entry(drop, pass, 0.5, p).empty());
}

TEST_CASE("links ramp after a retract; the defaults ramp roughing and plunge a ball nose")
{
    const HeightField relief = test::analytic_relief(50, 60, 0.2);
    MillJob job;
    job.finish_tool = tool::Cutter::ball(2.0);
    job.stepover_mm = 0.5;
    job.pattern = FinishPattern::contour;
    job.stepdown_mm = 0.5;
    CHECK(plan_mill(relief, job).stats.links.ramps == 0);
    job.finish_tool = tool::Cutter::flat(2.0);
    const MillPlan flat = plan_mill(relief, job);
    CHECK(flat.stats.links.ramps > 0);
    job.finish_tool = tool::Cutter::ball(2.0);
    job.ramp_deg = 5.0;
    CHECK(plan_mill(relief, job).stats.links.ramps > 0);
    job.ramp_deg = -1.0;
    job.rough_tool = tool::Cutter::flat(3.0);
    job.stepdown_mm = 1.0;
    CHECK(plan_mill(relief, job).stats.links.ramps > 0);
    job.ramp_deg = 0.0;
    CHECK(plan_mill(relief, job).stats.links.ramps == 0);
    job.ramp_deg = 90.0;
    CHECK_THROWS_AS(plan_mill(relief, job), InputError);
    // A ramp's feed never moves down faster than the plunge rate.
    bool ramp_feed = false;
    for (const Move& m : flat.program.operations.back().path.moves)
        if (const auto* f = std::get_if<FeedRate>(&m))
            ramp_feed |= f->mm_per_min ==
                         Approx(std::min(1000.0, 300.0 / std::sin(5.0 * std::numbers::pi / 180.0)));
    CHECK(ramp_feed);
}
