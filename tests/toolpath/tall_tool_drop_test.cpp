// Tall tools over shallow reliefs: DropCutter and TriangleDrop scan only as
// far from the axis as the relief's highest cell could still win
// (reach_above). Against brute force over every cell and face within the
// whole reach, near lone spikes, where the winner is far off and the cut
// footprint is just wide enough.
#include "basso/morph/brute_force.hpp"
#include "basso/toolpath/drop_cutter.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

using namespace basso;

namespace {

constexpr double minus_inf = -std::numeric_limits<double>::infinity();

/// Noise of 0.05 mm on 0.05 mm cells, and a few lone spikes and short level
/// ridges (1 to 4 cells along a row or a column) up to 1 mm high: beside a
/// ridge an edge's inner point is nearer the axis than its vertices and wins.
/// `tops`: the XY of each spike or ridge's first cell.
HeightField spiky_relief(std::uint32_t seed, std::vector<std::pair<double, double>>* tops = nullptr)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    HeightField f(40, 44, 0.05, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < f.rows(); ++r)
        for (int c = 0; c < f.cols(); ++c)
            f.at(r, c) = static_cast<float>(0.05 * u(rng) - 2.0);
    for (int k = 0; k < 6; ++k) {
        const int r = static_cast<int>(u(rng) * (f.rows() - 4));
        const int c = static_cast<int>(u(rng) * (f.cols() - 4));
        const int cells = 1 + static_cast<int>(u(rng) * 4.0);
        const bool along_row = u(rng) < 0.5;
        const float top = static_cast<float>(-1.9 + 0.9 * u(rng));
        if (tops)
            tops->emplace_back(f.x_of(c), f.y_of(r));
        for (int i = 0; i < cells; ++i)
            f.at(along_row ? r : r + i, along_row ? c + i : c) = top;
    }
    return f;
}

std::vector<tool::Cutter> tall_cutters()
{
    return {tool::Cutter::tapered_ball(0.3, 5.0, 1.6), tool::Cutter::vbit(1.6, 30.0, 0.1),
            tool::Cutter::vbit(1.6, 60.0), tool::Cutter::ball(1.6), tool::Cutter::flat(1.6)};
}

/// max over every cell within reach of h - lift (DropCutter::at on points).
double brute_at(const toolpath::DropCutter& drop, double x, double y)
{
    const HeightField& f = drop.relief();
    double best = minus_inf;
    for (int r = 0; r < f.rows(); ++r)
        for (int c = 0; c < f.cols(); ++c) {
            const double dx = (c + 0.5) * f.pixel() - x, dy = (f.rows() - r - 0.5) * f.pixel() - y;
            const double d2 = dx * dx + dy * dy;
            if (d2 <= drop.reach2())
                best = std::max(best, f.at(r, c) - drop.lift_at(d2));
        }
    return best;
}

/// max over every cell within reach of the segment of h - lift at its
/// distance (DropCutter::segment_bound on points), the same arithmetic.
double brute_segment(const toolpath::DropCutter& drop, double ax, double ay, double bx, double by)
{
    const HeightField& f = drop.relief();
    const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    double best = minus_inf;
    for (int r = 0; r < f.rows(); ++r)
        for (int c = 0; c < f.cols(); ++c) {
            const double qx = (c + 0.5) * f.pixel(), qy = (f.rows() - r - 0.5) * f.pixel();
            double t = len2 > 0 ? ((qx - ax) * dx + (qy - ay) * dy) / len2 : 0.0;
            t = std::clamp(t, 0.0, 1.0);
            const double ex = qx - (ax + t * dx), ey = qy - (ay + t * dy);
            const double d2 = ex * ex + ey * ey;
            if (d2 <= drop.reach2())
                best = std::max(best, f.at(r, c) - drop.lift_at(d2));
        }
    return best;
}

} // namespace

TEST_CASE("tall tools: the points' drop and segment bound equal brute force bit for bit")
{
    std::mt19937 rng(4242);
    std::uniform_real_distribution<double> u(-0.05, 1.05);
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
        const HeightField f = spiky_relief(seed);
        for (const tool::Cutter& cutter : tall_cutters())
            for (double margin : {0.0, 0.001}) {
                INFO("seed " << seed << ", " << cutter.describe() << ", margin " << margin);
                const toolpath::DropCutter drop(f, cutter, margin);
                for (int q = 0; q < 150; ++q) {
                    const double x = u(rng) * f.width_mm(), y = u(rng) * f.height_mm();
                    INFO("at " << x << " " << y);
                    CHECK(drop.at(x, y) == brute_at(drop, x, y));
                    const double bx = x + 0.4 * (u(rng) - 0.5), by = y + 0.4 * (u(rng) - 0.5);
                    CHECK(drop.segment_bound(x, y, bx, by) == brute_segment(drop, x, y, bx, by));
                }
            }
    }
}

TEST_CASE("tall tools: the triangles' drop equals the brute-force drop on triangles")
{
    std::mt19937 rng(977);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::uint32_t seed = 4; seed <= 5; ++seed) {
        std::vector<std::pair<double, double>> tops;
        const HeightField f = spiky_relief(seed, &tops);
        for (const tool::Cutter& cutter : tall_cutters()) {
            INFO("seed " << seed << ", " << cutter.describe());
            const toolpath::DropCutter drop(f, cutter, 0.0, toolpath::Surface::triangles);
            for (int q = 0; q < 60; ++q) {
                // Every other point beside a spike or ridge, a few tenths of a
                // millimetre off along a row or a column: its faces (a ridge's
                // edges) win from the rim of the cut footprint.
                double x = u(rng) * f.width_mm(), y = u(rng) * f.height_mm();
                if (q % 2 == 1) {
                    const auto& top = tops[static_cast<std::size_t>(q / 2) % tops.size()];
                    const double off = (0.1 + 0.3 * u(rng)) * (u(rng) < 0.5 ? -1.0 : 1.0);
                    const double side = 0.05 * (u(rng) - 0.5);
                    const bool across_x = u(rng) < 0.5;
                    x = top.first + (across_x ? off : side);
                    y = top.second + (across_x ? side : off);
                }
                INFO("at " << x << " " << y);
                const double expected = morph::brute_force_triangle_drop(f, cutter, x, y).z;
                CHECK(drop.at(x, y) == Approx(expected).margin(1e-6));
                // The segment bound stays above the drop all along (its
                // faces' part is cut to the same footprint).
                const double bx = x + 0.3 * (u(rng) - 0.5), by = y + 0.3 * (u(rng) - 0.5);
                const double bound = drop.segment_bound(x, y, bx, by);
                for (int k = 0; k <= 10; ++k) {
                    const double t = k / 10.0;
                    const double px = x + t * (bx - x), py = y + t * (by - y);
                    CHECK(bound >= morph::brute_force_triangle_drop(f, cutter, px, py).z - 1e-6);
                }
            }
        }
    }
}
