// What plan_mill emits keeps the rule against the triangulated surface: every
// feed move of the finishing program, sampled densely, stays above the
// brute-force drop-cutter on the triangles (morph::brute_force_triangle_drop)
// minus 10 % of the tolerance, on seeded stepped reliefs, for every cutter
// shape. The mutation: the same job planned on the cell-centre points
// (MillJob::surface) dips further, so this test sees the difference.
#include "toolpath_fixtures.hpp"
#include "triangle_fixtures.hpp"

#include "basso/morph/brute_force.hpp"
#include "basso/toolpath/plan.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// Deepest dip (mm) of the feed moves of `path` below the brute-force
/// triangle drop-cutter, sampled every 10 um.
double deepest_dip(const Toolpath& path, const HeightField& relief, const tool::Cutter& cutter)
{
    double below = 0.0;
    Vec3 at{0, 0, 1e9};
    for (const Move& m : path.moves) {
        const Vec3* end = motion_end(m);
        if (!std::holds_alternative<Line>(m) && !std::holds_alternative<Arc>(m)) {
            if (end)
                at = *end;
            continue;
        }
        FittedPass one{at, {m}};
        test::sample_pass(one, 0.01, [&](const Vec3& p) {
            const double z = morph::brute_force_triangle_drop(relief, cutter, p.x, p.y).z;
            if (std::isfinite(z))
                below = std::max(below, z - p.z);
        });
        at = *end;
    }
    return below;
}

} // namespace

TEST_CASE("plan_mill on triangles keeps the rule against the brute-force triangle drop, and on "
          "points would not")
{
    const double tol = 0.01;
    const tool::Cutter cutter = GENERATE(from_range(test::cutters_of_radius(0.6)));
    const double angle = GENERATE(0.0, 90.0);
    const std::uint32_t seed = GENERATE(3u, 8u);
    const HeightField relief = test::faceted_relief(seed, 12, 15, 0.2);
    INFO(cutter.describe() << " angle " << angle << " seed " << seed);
    MillJob job;
    job.finish_tool = cutter;
    job.stepover_mm = 0.34;
    job.tolerance_mm = tol;
    job.angle_deg = angle;
    const MillPlan plan = plan_mill(relief, job);
    REQUIRE(plan.program.operations.size() == 1);
    const double below = deepest_dip(plan.program.operations[0].path, relief, cutter);
    INFO("below " << below);
    CHECK(below <= 0.1 * tol + 1e-6);
    // The mutation: planned on the points, the same program dips further.
    job.surface = Surface::points;
    const MillPlan on_points = plan_mill(relief, job);
    const double below_points = deepest_dip(on_points.program.operations[0].path, relief, cutter);
    INFO("planned on points: below " << below_points);
    CHECK(below_points > 0.1 * tol);
}
