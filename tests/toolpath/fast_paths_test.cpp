// The planning's quick checks against the exact ones they stand in front of,
// on random reliefs for every cutter shape: a grid line's chord bound (the
// per-cell secant test before the full per-cell bound) never claims a chord
// fits (dips at most the allowed amount) that dense samples of the drop-cutter
// show dipping further; a
// stay-down link is allowed exactly when the samples and the full segment
// proof allow it.
#include "toolpath_fixtures.hpp"

#include "basso/toolpath/grid_line_scan.hpp"
#include "basso/toolpath/links.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// Smooth waves, a step and cell noise, in machine Z (<= 0).
HeightField wavy_relief(int rows, int cols, double pixel, std::uint32_t seed)
{
    HeightField f(rows, cols, pixel, 0.0f);
    f.set_pixel_known(true);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double fx = 0.5 + 2.0 * u(rng), fy = 0.5 + 2.0 * u(rng), step_c = cols * u(rng);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            double z = 0.7 * std::sin(fx * c * pixel) * std::cos(fy * r * pixel);
            z += 0.01 * u(rng);
            if (c > step_c)
                z += 0.5;
            f.at(r, c) = static_cast<float>(z);
        }
    return test::lowered_to_z0(std::move(f));
}

/// The link check as it was before the quick proof: samples every
/// p.sample_mm, then DropCutter::segment_bound on halves down to depth 12.
bool proven(const DropCutter& drop, const Vec3& a, const Vec3& b, const LinkParams& p, int depth)
{
    const double low = std::min(a.z, b.z) + p.clearance_mm;
    if (low >= drop.segment_bound(a.x, a.y, b.x, b.y) + p.offset_mm + 0.5 * p.clearance_mm)
        return true;
    if (depth >= 12)
        return false;
    const Vec3 m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z)};
    return proven(drop, a, m, p, depth + 1) && proven(drop, m, b, p, depth + 1);
}

bool reference_stay_down(const DropCutter& drop, const Vec3& a, const Vec3& b, const LinkParams& p)
{
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len > p.max_stay_down_mm)
        return false;
    const int n = std::max(1, static_cast<int>(std::ceil(len / p.sample_mm)));
    for (int k = 0; k <= n; ++k) {
        const double t = static_cast<double>(k) / n;
        const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
        const double z = a.z + t * (b.z - a.z) + p.clearance_mm;
        if (z < drop.at(x, y) + p.offset_mm + 0.5 * p.clearance_mm)
            return false;
    }
    return proven(drop, a, b, p, 0);
}

} // namespace

TEST_CASE("grid line chord bounds with the quick per-cell test hold against dense samples")
{
    const auto cutter =
        GENERATE(tool::Cutter::ball(1.5), tool::Cutter::flat(1.2), tool::Cutter::bull(1.6, 0.3),
                 tool::Cutter::vbit(1.5, 90.0), tool::Cutter::tapered_ball(0.5, 10.0, 2.0));
    const std::uint32_t seed = GENERATE(1u, 2u);
    const HeightField relief = wavy_relief(36, 40, 0.13, seed);
    const DropCutter drop(relief, cutter);
    const GridAxis axis = GENERATE(GridAxis::x, GridAxis::y);
    const GridRaster grid(drop, axis);
    INFO(cutter.describe() << " seed " << seed);
    const double perp_len = axis == GridAxis::x ? relief.height_mm() : relief.width_mm();
    const int n = axis == GridAxis::x ? relief.cols() : relief.rows();
    std::mt19937 rng(seed + 10);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int fitting = 0, checked = 0;
    for (int k = 0; k < 8; ++k) {
        const double perp = perp_len * u(rng);
        const GridLineScan line(grid, perp);
        for (int b = 1; b < n; ++b) {
            // A whole bracket, or a random piece of it (as the bisection makes).
            double s0 = line.along(b - 1), s1 = line.along(b);
            if (b % 3 == 0) {
                const double t0 = u(rng), t1 = u(rng);
                const double lo = std::min(t0, t1), hi = std::max(t0, t1);
                s0 = line.along(b - 1) + lo * relief.pixel();
                s1 = line.along(b - 1) + hi * relief.pixel();
                if (!(s1 > s0))
                    continue;
            }
            const GridLineScan::Hit h0 = line.at(s0), h1 = line.at(s1);
            for (double prune : {0.0003, 0.003, 0.03}) {
                const double bound = line.dip_bound(s0, h0, s1, h1, prune);
                ++checked;
                if (bound > prune)
                    continue;
                ++fitting;
                double dip = 0.0;
                for (int q = 1; q < 64; ++q) {
                    const double t = q / 64.0, s = s0 + t * (s1 - s0);
                    const double x = axis == GridAxis::x ? s : perp;
                    const double y = axis == GridAxis::x ? perp : s;
                    const double z = drop.at(x, y);
                    if (std::isfinite(z))
                        dip = std::max(dip, z - (h0.z + t * (h1.z - h0.z)));
                }
                INFO("bracket " << b << " s " << s0 << ".." << s1 << " prune " << prune);
                // Cells that cannot rise prune above the chord's lower end are left
                // out: a fitting bound promises the dip is within prune.
                REQUIRE(dip <= prune + 1e-9);
            }
        }
    }
    INFO(fitting << " of " << checked << " chords fit");
    CHECK(fitting > checked / 10);
    CHECK(fitting < checked);
}

TEST_CASE("stay-down links: the quick proof decides as the samples and the full proof do")
{
    const auto cutter =
        GENERATE(tool::Cutter::ball(1.5), tool::Cutter::flat(1.2), tool::Cutter::bull(1.6, 0.3),
                 tool::Cutter::vbit(1.5, 90.0), tool::Cutter::tapered_ball(0.5, 10.0, 2.0));
    const std::uint32_t seed = GENERATE(1u, 2u);
    const HeightField relief =
        seed == 1 ? wavy_relief(60, 64, 0.1, 7) : test::noisy_relief(41, 43, 0.3, 1.0f, 17);
    const DropCutter drop(relief, cutter);
    LinkParams p;
    p.clearance_mm = 0.3;
    p.offset_mm = seed == 1 ? 0.0 : 0.1;
    p.sample_mm = 0.1;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.5, 5.5), d(-1.0, 1.0), lift(-0.2, 0.6);
    int down = 0, up = 0;
    for (int k = 0; k < 300; ++k) {
        const double ax = u(rng), ay = u(rng);
        const double bx = ax + d(rng), by = ay + d(rng);
        const Vec3 a{ax, ay, drop.at(ax, ay) + lift(rng)}, b{bx, by, drop.at(bx, by) + lift(rng)};
        const bool fast = can_stay_down(drop, a, b, p);
        INFO(cutter.describe() << " link " << k);
        REQUIRE(fast == reference_stay_down(drop, a, b, p));
        (fast ? down : up) += 1;
    }
    CHECK(down > 20);
    CHECK(up > 20);
}
