// Raster finishing is gouge-free by construction: every emitted point is on
// or above the exact drop-cutter, and the fitted moves, sampled densely,
// never dip more than 10 % of the tolerance below it nor rise more than the
// tolerance above it.
#include "toolpath_fixtures.hpp"

#include "basso/core/error.hpp"
#include "basso/toolpath/fit.hpp"
#include "basso/toolpath/plan.hpp"
#include "basso/toolpath/raster.hpp"

#include <catch2/catch.hpp>

using namespace basso;
using namespace basso::toolpath;

namespace {

struct Deviation {
    double below = 0.0; // largest dip under the drop-cutter (>= 0)
    double above = 0.0; // largest rise over it
    std::size_t samples = 0;
};

Deviation check_passes(const DropCutter& drop, const std::vector<FittedPass>& passes)
{
    Deviation d;
    for (const FittedPass& pass : passes)
        test::sample_pass(pass, 0.005, [&](const Vec3& p) {
            const double z = drop.at(p.x, p.y);
            d.below = std::max(d.below, z - p.z);
            double above = p.z - z;
            // Where the drop-cutter jumps (a cell entering the rim of a cutter
            // with a finite rim height) the path goes vertical within the
            // profile's 2 um bisection limit; a sample there may see the level
            // on the far side of the jump: measure against the highest
            // drop-cutter within 3 um.
            if (above > 0)
                for (double dx : {-0.003, 0.0, 0.003})
                    for (double dy : {-0.003, 0.0, 0.003})
                        above = std::min(above, p.z - drop.at(p.x + dx, p.y + dy));
            d.above = std::max(d.above, above);
            ++d.samples;
        });
    return d;
}

std::vector<FittedPass> fit_all(const std::vector<Pass>& passes, double tol, bool arcs)
{
    FitParams f = fit_params(tol);
    f.arcs = arcs;
    std::vector<FittedPass> out;
    for (const Pass& p : passes)
        out.push_back(fit_pass(p, f));
    return out;
}

} // namespace

TEST_CASE("raster passes are on the CL surface and fitted within the tolerance rule")
{
    const double tol = 0.01;
    const HeightField relief = test::analytic_relief(60, 80, 0.2);
    const Boundary boundary(relief, {});
    const auto cutter =
        GENERATE(tool::Cutter::ball(3.175), tool::Cutter::flat(2.0), tool::Cutter::bull(3.0, 0.5));
    const double angle = GENERATE(0.0, 90.0, 30.0);
    const bool arcs = GENERATE(true, false);
    INFO(cutter.describe() << " angle " << angle << (arcs ? " arcs" : " lines"));
    const DropCutter drop(relief, cutter);
    RasterParams r;
    r.angle_deg = angle;
    r.stepover_mm = 0.7;
    r.profile = profile_params(tol, relief.pixel());
    const std::vector<Pass> passes = raster_passes(drop, boundary, r);
    REQUIRE(passes.size() >= 17);
    for (const Pass& pass : passes)
        for (const Vec3& p : pass.points) {
            REQUIRE(p.z >= drop.at(p.x, p.y) - 1e-6);
            REQUIRE(p.x >= -1e-9);
            REQUIRE(p.x <= relief.width_mm() + 1e-9);
            REQUIRE(p.y >= -1e-9);
            REQUIRE(p.y <= relief.height_mm() + 1e-9);
        }
    const std::vector<FittedPass> fitted = fit_all(passes, tol, arcs);
    std::size_t moves = 0, points = 0;
    for (std::size_t k = 0; k < passes.size(); ++k) {
        moves += fitted[k].moves.size();
        points += passes[k].points.size();
        // Every emitted end point is an input point, on or above the surface.
        const Vec3 e = fitted[k].end();
        REQUIRE(e.z >= drop.at(e.x, e.y) - 1e-6);
    }
    if (cutter.shape() != tool::Shape::flat)
        CHECK(moves * 10 < points * 9); // the fit merges samples
    const Deviation d = check_passes(drop, fitted);
    INFO("below " << d.below << " above " << d.above << " over " << d.samples << " samples");
    CHECK(d.below <= 0.1 * tol);
    CHECK(d.above <= tol);
}

TEST_CASE("raster on random noise stays gouge-free")
{
    const double tol = 0.02;
    const HeightField relief = test::noisy_relief(30, 30, 0.25, 1.0f, 5);
    const Boundary boundary(relief, {});
    const DropCutter drop(relief, tool::Cutter::ball(2.0));
    RasterParams r;
    r.stepover_mm = 0.5;
    r.angle_deg = 15.0;
    r.profile = profile_params(tol, relief.pixel());
    const auto fitted = fit_all(raster_passes(drop, boundary, r), tol, true);
    const Deviation d = check_passes(drop, fitted);
    INFO("below " << d.below << " above " << d.above);
    CHECK(d.below <= 0.1 * tol);
    CHECK(d.above <= tol);
}

TEST_CASE("raster patterns: spacing, zigzag, one-way climb and conventional, cross")
{
    const HeightField relief = test::analytic_relief(40, 50, 0.2); // 10 x 8 mm
    const Boundary boundary(relief, {});
    const DropCutter drop(relief, tool::Cutter::ball(2.0));
    RasterParams r;
    r.stepover_mm = 0.75;
    const auto zig = raster_passes(drop, boundary, r);
    REQUIRE(zig.size() == 12); // ceil(8 / 0.75) + 1 lines, first and last on the edges
    CHECK(zig.front().points.front().y == Approx(0.0).margin(1e-9));
    CHECK(zig.back().points.front().y == Approx(8.0));
    for (std::size_t k = 0; k + 1 < zig.size(); ++k)
        CHECK(zig[k + 1].points.front().y - zig[k].points.front().y <= 0.75 + 1e-9);
    CHECK(zig[0].points.front().x < zig[0].points.back().x);
    CHECK(zig[1].points.front().x > zig[1].points.back().x);

    r.pattern = RasterPattern::oneway;
    r.climb = false;
    for (const Pass& p : raster_passes(drop, boundary, r))
        CHECK(p.points.front().x < p.points.back().x);
    r.climb = true;
    for (const Pass& p : raster_passes(drop, boundary, r))
        CHECK(p.points.front().x > p.points.back().x);

    r.pattern = RasterPattern::cross;
    const auto cross = raster_passes(drop, boundary, r);
    REQUIRE(cross.size() == 12 + 15);
    CHECK(cross.back().plane == PassPlane::vertical_yz);
    CHECK(cross.back().points.front().x ==
          Approx(0.0).margin(1e-9)); // +90 deg: lines advance to -X
}

TEST_CASE("circle and silhouette boundaries keep the tool inside")
{
    HeightField relief = test::analytic_relief(40, 40, 0.25); // 10 x 10 mm
    const DropCutter drop(relief, tool::Cutter::ball(1.0));
    RasterParams r;
    r.stepover_mm = 0.4;
    const Boundary circle(relief, parse_boundary("circle:8"));
    for (const Pass& p : raster_passes(drop, circle, r))
        for (const Vec3& q : p.points)
            REQUIRE(std::hypot(q.x - 5.0, q.y - 5.0) <= 4.0 + 1e-6);
    CHECK_THROWS_AS(Boundary(relief, parse_boundary("circle:12")), InputError);
    CHECK_THROWS_AS(parse_boundary("square"), InputError);

    for (int r0 = 0; r0 < 40; ++r0)
        for (int c = 0; c < 40; ++c)
            relief.set_foreground(r0, c, r0 >= 10 && r0 < 30 && c >= 10 && c < 30);
    BoundaryParams sp = parse_boundary("silhouette");
    sp.margin_mm = 0.5;
    const Boundary sil(relief, sp);
    for (const Pass& p : raster_passes(drop, sil, r))
        for (const Vec3& q : p.points) {
            REQUIRE(q.x >= 2.5 - 0.5 - 0.26);
            REQUIRE(q.x <= 7.5 + 0.5 + 0.26);
        }
}
