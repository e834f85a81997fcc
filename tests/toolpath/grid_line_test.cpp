// The fast grid-line raster (GridRaster) against the brute-force drop-cutter:
// every emitted point is exact (on or above DropCutter::at), dense samples of
// the fitted moves stay within the tolerance rule, on random reliefs with
// steep walls and steps for every cutter shape; and machine_grid's contract.
#include "toolpath_fixtures.hpp"

#include "basso/core/error.hpp"
#include "basso/toolpath/fit.hpp"
#include "basso/toolpath/grid_line.hpp"
#include "basso/toolpath/plan.hpp"
#include "basso/toolpath/raster.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// Random smooth-ish heights plus vertical steps, walls and a narrow spike,
/// in machine Z (<= 0).
HeightField rough_relief(int rows, int cols, double pixel, std::uint32_t seed)
{
    HeightField f(rows, cols, pixel, 0.0f);
    f.set_pixel_known(true);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double fx = 0.5 + u(rng), fy = 0.5 + u(rng), step_c = cols * u(rng),
                 wall_r = rows * u(rng);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            double z = 0.6 * std::sin(fx * c * pixel) * std::cos(fy * r * pixel) + 0.05 * u(rng);
            if (c > step_c)
                z += 0.8; // a step across the rows
            if (std::abs(r - wall_r) < 1.5)
                z += 1.5; // a thin wall across the columns
            f.at(r, c) = static_cast<float>(z);
        }
    f.at(rows / 2, cols / 3) += 2.0f; // a one-cell spike
    return test::lowered_to_z0(std::move(f));
}

/// The highest drop-cutter within 3 um of (x, y): a vertical move at a jump
/// lies within the profile's 2 um bisection limit of it.
double nearby_max(const DropCutter& drop, double x, double y)
{
    double best = drop.at(x, y);
    for (double dx : {-0.003, 0.0, 0.003})
        for (double dy : {-0.003, 0.0, 0.003})
            best = std::max(best, drop.at(x + dx, y + dy));
    return best;
}

} // namespace

TEST_CASE("grid raster points are exact drop-cutter heights and fitted moves keep the rule")
{
    const double tol = 0.01;
    const auto cutter =
        GENERATE(tool::Cutter::ball(1.5), tool::Cutter::flat(1.2), tool::Cutter::bull(1.6, 0.3),
                 tool::Cutter::vbit(1.5, 90.0), tool::Cutter::tapered_ball(0.5, 10.0, 2.0));
    const double margin = GENERATE(0.0, 0.001);
    const std::uint32_t seed = GENERATE(1u, 2u);
    const int rows = seed == 1 ? 23 : 31, cols = seed == 1 ? 37 : 19;
    const HeightField relief = rough_relief(rows, cols, 0.17, seed);
    const DropCutter drop(relief, cutter, margin);
    const Boundary boundary(relief, {});
    const double angle = GENERATE(0.0, 90.0, 180.0, 270.0);
    // 0.34: lines on every second row / column; 0.5: between them (3 cells lose 32 %).
    const double stepover = GENERATE(0.34, 0.5);
    INFO(cutter.describe() << " margin " << margin << " seed " << seed << " angle " << angle
                           << " stepover " << stepover);
    RasterParams r;
    r.angle_deg = angle;
    r.stepover_mm = stepover;
    r.on_grid = true;
    r.profile = profile_params(tol, relief.pixel());
    const std::vector<Pass> passes = raster_passes(drop, boundary, r);
    REQUIRE(!passes.empty());
    std::size_t points = 0;
    for (const Pass& pass : passes)
        for (const Vec3& p : pass.points) {
            const double exact = drop.at(p.x, p.y);
            REQUIRE(p.z >= exact - 1e-9);
            REQUIRE(p.z <= nearby_max(drop, p.x, p.y) + tol);
            ++points;
        }
    FitParams fit = fit_params(tol);
    double below = 0.0, above = 0.0;
    for (const Pass& pass : passes) {
        const FittedPass fitted = fit_pass(pass, fit);
        // At least 8 samples per move: sample_pass's step from the longest move.
        double longest = 0.0;
        Vec3 at = fitted.start;
        for (const Move& m : fitted.moves)
            if (const Vec3* e = motion_end(m)) {
                longest = std::max(longest, std::hypot(e->x - at.x, e->y - at.y));
                at = *e;
            }
        test::sample_pass(fitted, std::min(0.005, std::max(longest, 1e-3) / 8), [&](const Vec3& p) {
            const double z = drop.at(p.x, p.y);
            below = std::max(below, z - p.z);
            if (p.z - z > 0)
                above = std::max(above, p.z - nearby_max(drop, p.x, p.y));
        });
    }
    INFO(points << " points, below " << below << " above " << above);
    CHECK(below <= 0.1 * tol);
    CHECK(above <= tol);
}

TEST_CASE("grid raster profiles equal the exact profile's points at every cell centre")
{
    // A line on a row sampled at cell centres: both profiles start from the
    // same exact heights; the grid one has a point at every centre.
    const HeightField relief = rough_relief(21, 29, 0.2, 7);
    const DropCutter drop(relief, tool::Cutter::ball(2.0), 0.001);
    const GridRaster rows(drop, GridAxis::x), cols(drop, GridAxis::y);
    REQUIRE(rows.lines() == 21);
    REQUIRE(cols.lines() == 29);
    const ProfileParams params = profile_params(0.01, relief.pixel());
    for (int i : {0, 5, 20}) {
        const auto line = rows.profile(i, relief.width_mm(), 0.0, params);
        REQUIRE(line.front().x == Approx(relief.width_mm()));
        REQUIRE(line.back().x == Approx(0.0).margin(1e-12));
        for (int c = 0; c < relief.cols(); ++c) {
            const double x = relief.x_of(c), y = relief.y_of(i);
            bool found = false;
            for (const Vec3& p : line)
                if (p.x == x) {
                    found = true;
                    CHECK(p.y == y);
                    CHECK(p.z == drop.at(x, y)); // bit-identical arithmetic
                }
            CHECK(found);
        }
    }
    const auto column = cols.profile(3, 0.3, 3.9, params);
    for (const Vec3& p : column) {
        CHECK(p.x == relief.x_of(3));
        CHECK(p.z >= drop.at(p.x, p.y) - 1e-12);
    }
}

TEST_CASE("grid raster lines lie on cell-centre rows, at most the stepover apart")
{
    const HeightField relief = test::analytic_relief(41, 50, 0.2); // 10 x 8.2 mm
    const Boundary boundary(relief, {});
    const DropCutter drop(relief, tool::Cutter::ball(2.0));
    RasterParams r;
    r.stepover_mm = 0.65; // 3 cells (0.6 mm), within 10 %
    r.on_grid = true;
    const auto zig = raster_passes(drop, boundary, r);
    REQUIRE(zig.size() == 15); // rows 40, 37, ..., 1 and the last row 0
    CHECK(zig.front().points.front().y == relief.y_of(40));
    CHECK(zig.back().points.front().y == relief.y_of(0));
    for (std::size_t k = 0; k + 1 < zig.size(); ++k) {
        const double gap = zig[k + 1].points.front().y - zig[k].points.front().y;
        CHECK(gap > 0);
        CHECK(gap <= 0.65);
    }
    CHECK(zig[0].points.front().x < zig[0].points.back().x);
    CHECK(zig[1].points.front().x > zig[1].points.back().x);
    CHECK(raster_line_spacing(relief, boundary, r) == Approx(0.6));
    r.pattern = RasterPattern::cross;
    const auto cross = raster_passes(drop, boundary, r);
    REQUIRE(cross.size() == 15 + 18); // columns 49, 46, ..., 1, 0
    CHECK(cross.back().plane == PassPlane::vertical_yz);
    CHECK(cross.back().points.front().x == relief.x_of(0)); // +90 deg: lines advance to -X
}

TEST_CASE("machine_grid keeps the relief grid; lines on rows within 10 % of the stepover")
{
    const MachineGrid same = machine_grid(0.125, 820, 640, 0.5);
    CHECK(same.refine == 1);
    CHECK(same.line_cells == 4);
    CHECK(same.spacing_mm == Approx(0.5));
    CHECK(same.lines_on_grid);
    const MachineGrid detail = machine_grid(0.125, 820, 640, 0.12); // below one cell
    CHECK(detail.refine == 1);
    CHECK(detail.pixel_mm == 0.125);
    CHECK_FALSE(detail.lines_on_grid);
    CHECK(detail.line_cells == 0);
    CHECK(detail.spacing_mm == 0.12);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        const double pixel = 0.02 + 0.5 * u(rng), stepover = 0.02 + 1.5 * u(rng);
        const MachineGrid g = machine_grid(pixel, 300, 200, stepover);
        INFO("pixel " << pixel << " stepover " << stepover);
        CHECK(g.refine == 1);
        CHECK(g.pixel_mm == pixel);
        CHECK(g.spacing_mm <= stepover * (1 + 1e-9));
        const int cells = static_cast<int>(std::floor(stepover / pixel + 1e-9));
        const bool fits = cells >= 1 && cells * pixel >= 0.9 * stepover;
        CHECK(g.lines_on_grid == fits);
        CHECK(g.line_cells == (fits ? cells : 0));
        if (fits)
            CHECK(g.spacing_mm == Approx(cells * pixel));
    }
    CHECK_THROWS_AS(machine_grid(0.1, 10, 10, 0.0), InputError);
    CHECK_THROWS_AS(machine_grid(0.0, 10, 10, 0.3), InputError);
}

namespace {

/// The drop-cutter by definition: every cell of the relief, no pruning.
double brute_drop(const HeightField& f, const tool::Cutter& cutter, double x, double y)
{
    double best = -std::numeric_limits<double>::infinity();
    const double r = cutter.radius();
    for (int row = 0; row < f.rows(); ++row)
        for (int c = 0; c < f.cols(); ++c) {
            const double d = std::hypot(f.x_of(c) - x, f.y_of(row) - y);
            if (d <= r * (1 + 1e-9))
                best = std::max(best, f.at(row, c) - cutter.height_at(std::min(d, r)));
        }
    return best;
}

} // namespace

TEST_CASE("axis lines between the cell-centre rows are exact drop-cutter profiles")
{
    // Lines at random offsets (not on rows or columns of cell centres):
    // every point is the brute-force drop-cutter there, and equals
    // DropCutter::at bit for bit; dense samples of the chords keep the rule.
    const double tol = 0.01;
    const auto cutter =
        GENERATE(tool::Cutter::ball(1.5), tool::Cutter::flat(1.2), tool::Cutter::bull(1.6, 0.3),
                 tool::Cutter::vbit(1.5, 90.0), tool::Cutter::tapered_ball(0.5, 10.0, 2.0));
    // Seed 5: long lines (several 64-cell chunks: GridLineScan skips the
    // chunks of rows that cannot win, which short lines never do).
    const std::uint32_t seed = GENERATE(3u, 4u, 5u);
    const int rows = seed == 3 ? 27 : seed == 4 ? 19 : 300, cols = seed == 3 ? 22 : 33;
    const HeightField relief = rough_relief(rows, seed == 5 ? 290 : cols, 0.17, seed);
    const DropCutter drop(relief, cutter);
    const GridAxis axis = GENERATE(GridAxis::x, GridAxis::y);
    const GridRaster grid(drop, axis);
    INFO(cutter.describe() << " seed " << seed << " axis " << (axis == GridAxis::x ? "x" : "y"));
    const ProfileParams params = profile_params(tol, relief.pixel());
    const double along_len = axis == GridAxis::x ? relief.width_mm() : relief.height_mm();
    const double perp_len = axis == GridAxis::x ? relief.height_mm() : relief.width_mm();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::size_t points = 0;
    double below = 0.0;
    for (int k = 0; k < 6; ++k) {
        // k = 0: just outside the grid's first centre line, else anywhere.
        const double perp = k == 0 ? 0.3 * relief.pixel() : perp_len * u(rng);
        const double s0 = along_len * u(rng), s1 = along_len * u(rng);
        const std::vector<Vec3> line = grid.profile_at(perp, s0, s1, params);
        REQUIRE(line.size() >= 2);
        CHECK((axis == GridAxis::x ? line.front().x : line.front().y) == Approx(s0).margin(1e-12));
        for (std::size_t i = 0; i < line.size(); ++i) {
            const Vec3& p = line[i];
            CHECK((axis == GridAxis::x ? p.y : p.x) == perp);
            const double exact = drop.at(p.x, p.y);
            const double expected = std::isfinite(exact) ? exact : drop.floor_z();
            if (std::isfinite(exact) && (seed != 5 || i % 31 == 0))
                REQUIRE(exact == Approx(brute_drop(relief, cutter, p.x, p.y)).margin(1e-9));
            // The upper end of a vertical move at a jump rides above its XY;
            // every other point is the drop-cutter, with the very arithmetic of at().
            const bool vertical_top =
                (i + 1 < line.size() && line[i + 1].x == p.x && line[i + 1].y == p.y &&
                 line[i + 1].z < p.z) ||
                (i > 0 && line[i - 1].x == p.x && line[i - 1].y == p.y && line[i - 1].z < p.z);
            if (vertical_top) {
                REQUIRE(p.z >= expected);
                REQUIRE(p.z <= nearby_max(drop, p.x, p.y) + 1e-12);
            } else {
                REQUIRE(p.z == expected);
            }
            ++points;
        }
        for (std::size_t i = 0; i + 1 < line.size(); ++i)
            for (int q = 1; q < 16; ++q) {
                const double t = q / 16.0;
                const Vec3& a = line[i];
                const Vec3& b = line[i + 1];
                const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
                const double z = drop.at(x, y);
                if (std::isfinite(z))
                    below = std::max(below, z - (a.z + t * (b.z - a.z)));
            }
    }
    INFO(points << " points, below " << below);
    CHECK(below <= params.below_mm + 1e-9);
}

TEST_CASE("grid raster lines between rows are evenly spread, at most the stepover apart")
{
    const HeightField relief = test::analytic_relief(41, 50, 0.2); // 10 x 8.2 mm
    const Boundary boundary(relief, {});
    const DropCutter drop(relief, tool::Cutter::ball(2.0));
    RasterParams r;
    r.stepover_mm = 0.33; // one cell (0.2) would lose 39 %
    r.on_grid = true;
    const auto zig = raster_passes(drop, boundary, r);
    // From row 40 to row 0: 8 mm in ceil(8 / 0.33) = 25 gaps of 0.32 mm.
    REQUIRE(zig.size() == 26);
    CHECK(zig.front().points.front().y == relief.y_of(40));
    CHECK(zig.back().points.front().y == relief.y_of(0));
    for (std::size_t k = 0; k + 1 < zig.size(); ++k) {
        const double gap = zig[k + 1].points.front().y - zig[k].points.front().y;
        CHECK(gap == Approx(0.32));
    }
    CHECK(raster_line_spacing(relief, boundary, r) == Approx(0.32));
    r.angle_deg = 90.0;
    const auto cols = raster_passes(drop, boundary, r);
    // Columns 49 to 0: 9.8 mm in 30 gaps of 0.3267 mm.
    REQUIRE(cols.size() == 31);
    CHECK(cols.front().points.front().x == relief.x_of(49));
    CHECK(cols.back().points.front().x == relief.x_of(0));
    CHECK(raster_line_spacing(relief, boundary, r) == Approx(9.8 / 30));
    // A stepover below the pixel: still never more than the stepover apart.
    r.stepover_mm = 0.12;
    r.angle_deg = 0.0;
    const auto fine = raster_passes(drop, boundary, r);
    REQUIRE(fine.size() == 68); // ceil(8 / 0.12) = 67 gaps
    CHECK(raster_line_spacing(relief, boundary, r) <= 0.12);
}
