// A flat, masked background floor (examples/library/carve_dome.cpp): the
// drop-cutter counts background cells at their stored height, and on the
// cell-centre model it dips t(pixel / 2) between two centres of a grid line;
// plan_mill follows that exact surface within the rule, so the finishing
// pass on the floor runs below the floor's height between centres.
#include "toolpath_fixtures.hpp"

#include "basso/toolpath/plan.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// 48 x 48 cells of 0.25 mm at Z -2, background; a dome of foreground in
/// the middle up to Z 0, never lower than the floor.
HeightField dome_on_floor()
{
    HeightField f(48, 48, 0.25, -2.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < f.rows(); ++r)
        for (int c = 0; c < f.cols(); ++c) {
            const double x = f.x_of(c) - 6.0, y = f.y_of(r) - 6.0;
            const double q = 1.0 - (x * x + y * y) / 16.0; // radius 4 mm
            f.set_foreground(r, c, q > 0);
            if (q > 0)
                f.at(r, c) = static_cast<float>(-2.0 + 2.0 * std::sqrt(q));
        }
    return f;
}

} // namespace

TEST_CASE("a flat background floor: the plan follows the drop-cutter's dips between centres",
          "[plan][floor]")
{
    const HeightField relief = dome_on_floor();
    MillJob job;
    job.finish_tool = tool::Cutter::ball(3.0);
    job.stepover_mm = 0.5;
    // The points' drop-cutter dips between the centres (on the triangles the
    // floor is flat): plan on the points to check the plan follows it.
    job.surface = Surface::points;
    const double tol = job.tolerance_mm;
    const DropCutter drop(relief, job.finish_tool);
    // On the first grid line (Y 0.125, all cells within reach background at -2):
    // at a cell centre the floor, half a cell off it R - sqrt(R^2 - (px/2)^2) lower.
    const double dip = 1.5 - std::sqrt(1.5 * 1.5 - 0.125 * 0.125); // 5.2 um
    CHECK(drop.at(0.125, 0.125) == Approx(-2.0).margin(1e-12));
    CHECK(drop.at(0.25, 0.125) == Approx(-2.0 - dip).margin(1e-12));
    CHECK(dip > 0.5 * tol);

    const MillPlan plan = plan_mill(relief, job);
    REQUIRE(plan.program.operations.size() == 1);
    // Every feed move on that line: within [-0.1, +1] tolerance of the exact
    // drop-cutter; it reaches below the floor by about dip - 0.25 tol (the
    // raster points' lift), and never by more than dip + 0.1 tol.
    double lowest = 0.0, worst_below = 0.0, worst_above = -1.0;
    std::size_t samples = 0;
    Vec3 at{0, 0, 1e9};
    for (const Move& m : plan.program.operations[0].path.moves) {
        const Vec3* end = motion_end(m);
        if (!end)
            continue;
        const bool on_line = std::fabs(at.y - 0.125) < 1e-9 && std::fabs(end->y - 0.125) < 1e-9 &&
                             std::fabs(end->x - at.x) > 1e-9;
        if (on_line && (std::holds_alternative<Line>(m) || std::holds_alternative<Arc>(m))) {
            test::sample_pass(FittedPass{at, {m}}, 0.005, [&](const Vec3& p) {
                const double rise = p.z - drop.at(p.x, p.y);
                worst_below = std::max(worst_below, -rise);
                worst_above = std::max(worst_above, rise);
                lowest = std::min(lowest, p.z);
                ++samples;
            });
        }
        at = *end;
    }
    INFO("lowest " << lowest << " below " << worst_below << " above " << worst_above << " dip "
                   << dip << " samples " << samples);
    REQUIRE(samples > 1000);
    CHECK(worst_below <= 0.1 * tol);
    CHECK(worst_above <= tol);
    CHECK(lowest >= -2.0 - dip - 0.1 * tol);
    CHECK(lowest == Approx(-2.0 - dip + 0.25 * tol).margin(0.1 * tol));
}
