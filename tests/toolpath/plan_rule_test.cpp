// The tolerance rule on what plan_mill emits, not just on the passes it is
// built from: finishing moves (lifted raster points, fitted lines and arcs)
// sampled densely against the exact drop-cutter on the triangulated surface
// (DropCutter Surface::triangles, what plan_mill plans on) never dip more than 10 % of
// the tolerance below it, and the moves that ride the surface never rise more
// than the tolerance above it.
#include "toolpath_fixtures.hpp"

#include "basso/toolpath/plan.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace basso;
using namespace basso::toolpath;

namespace {

struct Deviation {
    double below = 0.0;     ///< deepest dip under the drop-cutter, any feed move
    double above = 0.0;     ///< highest rise over it, moves that ride the surface
    std::size_t riding = 0; ///< how many moves ride the surface
};

/// Samples every Line / Arc of `path` at most 5 um apart. A move rides the
/// surface when it runs along the raster direction `angle_deg` with both
/// ends within the tolerance above the drop-cutter (links between lines,
/// which may cross lower ground, and vertical moves at jumps do not).
Deviation deviation(const Toolpath& path, const DropCutter& drop, const DropCutter& grown,
                    double tol, double angle_deg)
{
    const double ux = std::cos(angle_deg * M_PI / 180), uy = std::sin(angle_deg * M_PI / 180);
    Deviation d;
    Vec3 at{0, 0, 1e9};
    for (const Move& m : path.moves) {
        if (!std::holds_alternative<Line>(m) && !std::holds_alternative<Arc>(m)) {
            if (const Vec3* end = motion_end(m))
                at = *end;
            continue;
        }
        const Vec3 end = *motion_end(m);
        const auto rise = [&](const Vec3& p) { return p.z - drop.at(p.x, p.y); };
        const double dx = end.x - at.x, dy = end.y - at.y;
        const bool along =
            std::hypot(dx, dy) > 1e-6 && std::fabs(dx * uy - dy * ux) <= 1e-6 * std::hypot(dx, dy);
        const bool riding = along && rise(at) <= tol && rise(end) <= tol;
        d.riding += riding;
        FittedPass one{at, {m}};
        test::sample_pass(one, 0.005, [&](const Vec3& p) {
            d.below = std::max(d.below, -rise(p));
            // The rise is measured against the 1 um wider cutter plan_mill
            // plans with (posts round XY to 1 um: DropCutter's rim margin) —
            // where a cell sits right at the rim that margin reaches ~45 um
            // along the line — and, at a wall, where the drop-cutter jumps
            // within the profile's 2 um bisection limit, against the highest
            // drop within 10 um along the line.
            if (riding) {
                double top = grown.at(p.x, p.y);
                for (double e : {-0.01, -0.003, 0.003, 0.01})
                    top = std::max(top, grown.at(p.x + e * ux, p.y + e * uy));
                d.above = std::max(d.above, p.z - top);
            }
        });
        at = end;
    }
    return d;
}

/// The rule for one cutter on one relief at one tolerance and raster angle
/// (one test case each, so that ctest -j spreads the suite's longest test
/// over the cores).
void check_rule(const tool::Cutter& cutter, bool noisy_relief, double tol, double angle)
{
    INFO(cutter.describe() << " tolerance " << tol << " angle " << angle
                           << (noisy_relief ? " noise" : ""));
    const HeightField relief = noisy_relief ? test::noisy_relief(31, 37, 0.25, 1.5f, 11)
                                            : test::analytic_relief(47, 61, 0.2);
    MillJob job;
    job.finish_tool = cutter;
    job.stepover_mm = 0.6;
    job.tolerance_mm = tol;
    job.angle_deg = angle;
    const MillPlan plan = plan_mill(relief, job);
    REQUIRE(plan.program.operations.size() == 1);
    // plan_mill plans on the triangulated surface (MillJob::surface), so
    // that is what the rule is measured against.
    const DropCutter drop(relief, cutter, 0.0, Surface::triangles),
        grown(relief, cutter, 0.001, Surface::triangles);
    const Deviation d = deviation(plan.program.operations[0].path, drop, grown, tol, angle);
    INFO("below " << d.below << " above " << d.above << " riding moves " << d.riding);
    REQUIRE(d.riding > 50);
    CHECK(d.below <= 0.1 * tol);
    CHECK(d.above <= tol);
}

tool::Cutter ball()
{
    return tool::Cutter::ball(3.175);
}
tool::Cutter flat()
{
    return tool::Cutter::flat(2.0);
}
tool::Cutter bull()
{
    return tool::Cutter::bull(3.0, 0.5);
}
tool::Cutter tapered()
{
    return tool::Cutter::tapered_ball(0.5, 10.0, 6.0);
}
constexpr bool analytic = false, noisy = true;

} // namespace

// One test case per cutter x relief x tolerance x angle (48 ctest tests):
// as one case they took 200 s, the tapered ball on the analytic relief
// alone 85 s per tolerance.
#define BASSO_RULE_CASE(what, cutter, relief, tol, angle)                                          \
    TEST_CASE("plan_mill keeps the tolerance rule against the exact drop-cutter: " what            \
              ", angle " #angle,                                                                   \
              "[plan][rule]")                                                                      \
    {                                                                                              \
        check_rule(cutter(), relief, tol, angle);                                                  \
    }
#define BASSO_RULE_CASES(what, cutter, relief, tol)                                                \
    BASSO_RULE_CASE(what, cutter, relief, tol, 0)                                                  \
    BASSO_RULE_CASE(what, cutter, relief, tol, 90)                                                 \
    BASSO_RULE_CASE(what, cutter, relief, tol, 30)

BASSO_RULE_CASES("ball, analytic relief, tolerance 0.01", ball, analytic, 0.01)
BASSO_RULE_CASES("ball, analytic relief, tolerance 0.05", ball, analytic, 0.05)
BASSO_RULE_CASES("ball, noisy relief, tolerance 0.01", ball, noisy, 0.01)
BASSO_RULE_CASES("ball, noisy relief, tolerance 0.05", ball, noisy, 0.05)
BASSO_RULE_CASES("flat, analytic relief, tolerance 0.01", flat, analytic, 0.01)
BASSO_RULE_CASES("flat, analytic relief, tolerance 0.05", flat, analytic, 0.05)
BASSO_RULE_CASES("flat, noisy relief, tolerance 0.01", flat, noisy, 0.01)
BASSO_RULE_CASES("flat, noisy relief, tolerance 0.05", flat, noisy, 0.05)
BASSO_RULE_CASES("bull, analytic relief, tolerance 0.01", bull, analytic, 0.01)
BASSO_RULE_CASES("bull, analytic relief, tolerance 0.05", bull, analytic, 0.05)
BASSO_RULE_CASES("bull, noisy relief, tolerance 0.01", bull, noisy, 0.01)
BASSO_RULE_CASES("bull, noisy relief, tolerance 0.05", bull, noisy, 0.05)
BASSO_RULE_CASES("tapered, analytic relief, tolerance 0.01", tapered, analytic, 0.01)
BASSO_RULE_CASES("tapered, analytic relief, tolerance 0.05", tapered, analytic, 0.05)
BASSO_RULE_CASES("tapered, noisy relief, tolerance 0.01", tapered, noisy, 0.01)
BASSO_RULE_CASES("tapered, noisy relief, tolerance 0.05", tapered, noisy, 0.05)
