// GridRaster's shared row tables (lines on the grid look their rows' lift
// and face kernels up instead of building them) and the table bounds that
// rule vertices out before the exact ones (GridLineScan::blocks_above): a
// fast scan answers exactly as one that builds its own tables and uses the
// exact bounds alone, on and off the grid, at the edge rows, on triangles
// and on points.
#include "triangle_fixtures.hpp"

#include "basso/toolpath/grid_line_scan.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <vector>

using namespace basso;
using namespace basso::toolpath;

namespace {

void require_same_hit(const GridLineScan::Hit& a, const GridLineScan::Hit& b)
{
    REQUIRE(a.z == b.z);
    REQUIRE(a.p == b.p);
    REQUIRE(a.a == b.a);
    REQUIRE(a.face.r == b.face.r);
    REQUIRE(a.face.c == b.face.c);
    REQUIRE(a.face.k == b.face.k);
    REQUIRE(a.lift == b.lift);
}

/// The line at `perp`, fast and not: the same heights,
/// winners and chord bounds at every centre and at random points.
void check_same_line(const GridRaster& grid, double perp, double pixel, int n, std::mt19937& rng)
{
    const GridLineScan fast(grid, perp, true), own(grid, perp, false);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int b = 0; b <= n; ++b) {
        // Both ends inside bracket b (beyond the end centres at b = 0 and n).
        const double base = (b - 0.5) * pixel;
        const double t0 = u(rng), t1 = u(rng);
        const double s0 =
            b % 2 == 0 ? base + std::min(t0, t1) * pixel : fast.along(std::max(0, b - 1));
        const double s1 =
            b % 2 == 0 ? base + std::max(t0, t1) * pixel : fast.along(std::min(n - 1, b));
        for (double lift : {0.0, 0.001}) {
            const GridLineScan::Hit h0 = fast.at(s0, lift), h1 = fast.at(s1, lift);
            require_same_hit(h0, own.at(s0, lift));
            require_same_hit(h1, own.at(s1, lift));
            if (!(s1 > s0))
                continue;
            for (double prune : {0.0003, 0.003, 0.03}) {
                REQUIRE(fast.dip_bound(s0, h0, s1, h1, prune) ==
                        own.dip_bound(s0, h0, s1, h1, prune));
                REQUIRE(fast.face_dip(s0, h0.z, s1, h1.z, prune) ==
                        own.face_dip(s0, h0.z, s1, h1.z, prune));
            }
            REQUIRE(fast.rise_bound(s0, h0, s1, h1) == own.rise_bound(s0, h0, s1, h1));
        }
    }
}

} // namespace

TEST_CASE("fast grid lines (shared row tables and table bounds first) answer as exact ones")
{
    const tool::Cutter cutter = GENERATE(from_range(test::cutters_of_radius(0.5)));
    const Surface surface = GENERATE(Surface::triangles, Surface::points);
    const GridAxis axis = GENERATE(GridAxis::x, GridAxis::y);
    const double margin = GENERATE(0.0, 0.001);
    const std::uint32_t seed = 31;
    // Square, and long lines (several of row_scans' 32-cell chunks to skip).
    const bool long_lines = GENERATE(false, true);
    const double pixel = long_lines ? 0.03 : 0.07;
    const HeightField relief = long_lines ? test::faceted_relief(seed, 14, 170, pixel)
                                          : test::faceted_relief(seed, 26, 23, pixel);
    const DropCutter drop(relief, cutter, margin, surface);
    const GridRaster grid(drop, axis);
    INFO(cutter.describe() << " margin " << margin << " axis " << (axis == GridAxis::x ? "x" : "y")
                           << (surface == Surface::triangles ? " triangles" : " points"));
    const int lines = grid.lines();
    const int n = axis == GridAxis::x ? relief.cols() : relief.rows();
    const double perp_len = lines * pixel;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // The edge lines and their neighbours (rows beyond the edge, edge rows
    // of vertices with blocks on one side), inner ones, and lines between rows.
    std::vector<double> perps;
    for (int i : {0, 1, 2, lines / 2, lines - 2, lines - 1})
        perps.push_back(grid.line_coord(i));
    for (int k = 0; k < 3; ++k)
        perps.push_back(perp_len * u(rng));
    for (double perp : perps) {
        INFO("line at " << perp);
        check_same_line(grid, perp, pixel, n, rng);
    }
}
