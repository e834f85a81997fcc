// Toolpaths on the triangulated surface (DropCutter Surface::triangles, itself
// checked against morph::brute_force_triangle_drop): grid-line chord bounds,
// grid rasters and roughing floors against dense samples of the triangle
// drop-cutter, for every cutter shape; and the mutation check: the same
// programs planned on the cell-centre points (no edge or facet contacts) do
// dip below the triangles by more than the rule allows, so these tests see it.
#include "toolpath_fixtures.hpp"
#include "triangle_fixtures.hpp"

#include "basso/toolpath/fit.hpp"
#include "basso/toolpath/grid_line_scan.hpp"
#include "basso/toolpath/plan.hpp"
#include "basso/toolpath/raster.hpp"
#include "basso/toolpath/roughing.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// Deepest dip (mm) of fitted passes below `reference`, sampled densely.
double deepest_dip(const DropCutter& reference, const std::vector<Pass>& passes, double tol)
{
    const FitParams fit = fit_params(tol);
    double below = 0.0;
    for (const Pass& pass : passes) {
        const FittedPass fitted = fit_pass(pass, fit);
        test::sample_pass(fitted, 0.02, [&](const Vec3& p) {
            const double z = reference.at(p.x, p.y);
            if (std::isfinite(z))
                below = std::max(below, z - p.z);
        });
    }
    return below;
}

std::vector<Pass> grid_raster(const DropCutter& drop, double angle, double tol)
{
    RasterParams r;
    r.angle_deg = angle;
    r.stepover_mm = 0.34;
    r.on_grid = true;
    r.profile = profile_params(tol, drop.relief().pixel());
    return raster_passes(drop, Boundary(drop.relief(), {}), r);
}

} // namespace

namespace {

/// Grid lines on and between rows of `relief` (triangles, margin `margin`):
/// every height equals DropCutter::at (with `lift`: at or at most `lift`
/// above it), every chord that fits lies within its bound of 64 samples of
/// the triangle drop, and some chords fit.
void check_grid_lines(const HeightField& relief, const tool::Cutter& cutter, std::uint32_t seed,
                      GridAxis axis, double margin, double lift)
{
    const DropCutter drop(relief, cutter, margin, Surface::triangles);
    const GridRaster grid(drop, axis);
    INFO(cutter.describe() << " seed " << seed << " pixel " << relief.pixel() << " lift " << lift);
    const double perp_len = axis == GridAxis::x ? relief.height_mm() : relief.width_mm();
    const int n = axis == GridAxis::x ? relief.cols() : relief.rows();
    std::mt19937 rng(seed + 20);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int fitting = 0, checked = 0, lifted = 0;
    for (int k = 0; k < 5; ++k) {
        // Lines on a row of centres and between rows.
        const double perp = k == 0 ? grid.line_coord(n / 3) : perp_len * u(rng);
        const GridLineScan line(grid, perp);
        const auto xy = [&](double s) {
            return axis == GridAxis::x ? std::pair{s, perp} : std::pair{perp, s};
        };
        for (int b = 1; b < n; ++b) {
            double s0 = line.along(b - 1), s1 = line.along(b);
            if (b % 3 == 0) {
                const double t0 = u(rng), t1 = u(rng);
                s0 = line.along(b - 1) + std::min(t0, t1) * relief.pixel();
                s1 = line.along(b - 1) + std::max(t0, t1) * relief.pixel();
                if (!(s1 > s0))
                    continue;
            }
            const GridLineScan::Hit h0 = line.at(s0, lift), h1 = line.at(s1, lift);
            const auto [x0, y0] = xy(s0);
            const double exact = drop.at(x0, y0);
            if (lift == 0.0) {
                REQUIRE(h0.z == exact);
            } else {
                REQUIRE(h0.z >= exact);
                REQUIRE(h0.z <= exact + lift + 1e-12);
                REQUIRE(h0.lift <= lift + 1e-12);
                lifted += h0.z > exact;
            }
            for (double prune : {0.0003, 0.003, 0.03}) {
                const double bound = line.dip_bound(s0, h0, s1, h1, prune);
                const double rise = line.rise_bound(s0, h0, s1, h1);
                ++checked;
                double dip = 0.0, up = 0.0;
                for (int q = 1; q < 64; ++q) {
                    const double t = q / 64.0;
                    const auto [x, y] = xy(s0 + t * (s1 - s0));
                    const double z = drop.at(x, y), chord = h0.z + t * (h1.z - h0.z);
                    dip = std::max(dip, z - chord);
                    up = std::max(up, chord - z);
                }
                INFO("bracket " << b << " s " << s0 << ".." << s1 << " prune " << prune);
                REQUIRE(up <= rise + 1e-9);
                if (bound > prune)
                    continue;
                ++fitting;
                REQUIRE(dip <= prune + 1e-9);
            }
        }
    }
    INFO(fitting << " of " << checked << " chords fit, " << lifted << " samples lifted");
    CHECK(fitting > checked / 10);
    CHECK(fitting < checked);
    if (lift > 0.0)
        CHECK(lifted > 0); // the bounded faces are exercised, not only solved ones
}

} // namespace

TEST_CASE("grid line on triangles: exact heights, chord bounds hold against dense samples")
{
    const tool::Cutter cutter = GENERATE(from_range(test::cutters_of_radius(0.7)));
    const std::uint32_t seed = GENERATE(1u, 2u);
    const GridAxis axis = GENERATE(GridAxis::x, GridAxis::y);
    // lift 0.001: faces within a micrometre of the vertices are bounded, not
    // solved (ProfileParams::lift_mm, 0.1 of the 0.01 mm tolerance).
    const double lift = GENERATE(0.0, 0.001);
    check_grid_lines(test::faceted_relief(seed, 30, 34, 0.13), cutter, seed, axis, 0.0, lift);
}

TEST_CASE("grid line on triangles, fine cells and steep walls: the face tables miss no face")
{
    // 0.05 mm cells under a 0.7 mm radius (the row tables' kernels 16 cells
    // wide), steps of 0.3-1.8 mm over one cell, mill's 1 um rim margin.
    const tool::Cutter cutter = GENERATE(from_range(test::cutters_of_radius(0.7)));
    const std::uint32_t seed = GENERATE(3u, 4u);
    const GridAxis axis = GENERATE(GridAxis::x, GridAxis::y);
    const double lift = GENERATE(0.0, 0.001);
    check_grid_lines(test::faceted_relief(seed, 40, 36, 0.05), cutter, seed, axis, 0.001, lift);
}

TEST_CASE("grid rasters on triangles keep the rule and planned on points would not")
{
    const double tol = 0.01;
    const tool::Cutter cutter = GENERATE(from_range(test::cutters_of_radius(0.6)));
    const double angle = GENERATE(0.0, 90.0);
    const HeightField relief = test::faceted_relief(7, 12, 15, 0.2);
    const DropCutter tri(relief, cutter, 0.0, Surface::triangles);
    const DropCutter points(relief, cutter);
    INFO(cutter.describe() << " angle " << angle);
    const std::vector<Pass> passes = grid_raster(tri, angle, tol);
    REQUIRE(!passes.empty());
    for (const Pass& pass : passes)
        for (const Vec3& p : pass.points)
            REQUIRE(p.z >= tri.at(p.x, p.y) - 1e-9);
    const double below = deepest_dip(tri, passes, tol);
    INFO("below " << below);
    CHECK(below <= 0.1 * tol + 1e-9);
    // The mutation: without the edge and facet contacts the same check fails.
    const double below_points = deepest_dip(tri, grid_raster(points, angle, tol), tol);
    INFO("planned on points: below " << below_points);
    CHECK(below_points > 0.1 * tol);
}

TEST_CASE("roughing floors on triangles leave the allowance all along")
{
    // Two shapes: the bisection of intervals a face may block is slow (the
    // planner does not use triangles for roughing yet).
    const tool::Cutter cutter = GENERATE(tool::Cutter::flat(2.4), tool::Cutter::vbit(2.4, 90.0));
    const HeightField relief = test::faceted_relief(11, 14, 16, 0.4);
    INFO(cutter.describe());
    RoughParams p;
    p.stepdown_mm = 0.6;
    p.allowance_mm = 0.0;
    p.stepover_mm = 0.7;
    const auto worst_of = [&](const DropCutter& plan_on) {
        const DropCutter tri(relief, cutter, 0.0, Surface::triangles);
        double worst = -1e9;
        for (const Pass& pass : roughing_passes(plan_on, Boundary(relief, {}), p)) {
            const Vec3 a = pass.points.front(), b = pass.points.back();
            for (int j = 0; j <= 800; ++j) {
                const double t = j / 800.0;
                worst = std::max(worst, tri.at(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)) +
                                            p.allowance_mm - a.z);
            }
        }
        return worst;
    };
    const double worst = worst_of(DropCutter(relief, cutter, 0.0, Surface::triangles));
    INFO("deepest cut into the allowance " << worst << " mm");
    CHECK(worst <= 1e-9);
    if (cutter.shape() == tool::Shape::flat)
        CHECK(worst_of(DropCutter(relief, cutter)) > 1e-3); // the mutation
}
