// Roughing layers: every pass lies where the tool may stand at its layer's Z
// (drop-cutter + allowance below it) all along, not just at the samples the
// layer scan takes — checked densely on coarse random grids.
#include "toolpath_fixtures.hpp"

#include "basso/toolpath/roughing.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace basso;
using namespace basso::toolpath;

TEST_CASE("roughing passes leave the allowance between their samples on a coarse grid")
{
    const auto cutter = GENERATE(tool::Cutter::flat(3.175), tool::Cutter::ball(3.175));
    const std::uint32_t seed = GENERATE(1u, 2u, 3u);
    INFO(cutter.describe() << " seed " << seed);
    // Smooth bumps, a ridge and a step, plus isolated spikes: the cells a
    // sampled scan misses.
    HeightField relief = test::analytic_relief(33, 37, 0.5);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> pick(0, static_cast<int>(relief.size()) - 1);
    for (int k = 0; k < 25; ++k) {
        float& v = relief.heights()[static_cast<std::size_t>(pick(rng))];
        v = std::min(0.0f, v + 1.5f);
    }
    const DropCutter drop(relief, cutter);
    const Boundary boundary(relief, {});
    RoughParams p;
    p.stepdown_mm = 0.7;
    p.allowance_mm = 0.2;
    p.stepover_mm = 0.45; // lines between cell rows too
    const std::vector<Pass> passes = roughing_passes(drop, boundary, p);
    REQUIRE(passes.size() > 20);
    double worst = -1e9;
    for (const Pass& pass : passes) {
        const Vec3 a = pass.points.front(), b = pass.points.back();
        for (int j = 0; j <= 400; ++j) {
            const double t = j / 400.0;
            const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
            worst = std::max(worst, drop.at(x, y) + p.allowance_mm - a.z);
        }
    }
    INFO("deepest cut into the allowance " << worst << " mm");
    CHECK(worst <= 1e-9);
}

TEST_CASE("roughing passes cover every cell centre where the tool may stand")
{
    // Nothing the tool may reach at a layer is left out: at the X of every
    // cell centre on every line (between cell rows too), a free position
    // lies on one of that layer's passes.
    const auto cutter = GENERATE(tool::Cutter::flat(2.0), tool::Cutter::ball(2.5));
    const std::uint32_t seed = GENERATE(4u, 5u);
    INFO(cutter.describe() << " seed " << seed);
    HeightField relief = test::analytic_relief(29, 41, 0.4);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> pick(0, static_cast<int>(relief.size()) - 1);
    for (int k = 0; k < 15; ++k) // spikes
        relief.heights()[static_cast<std::size_t>(pick(rng))] += 1.0f;
    const DropCutter drop(relief, cutter);
    const Boundary boundary(relief, {});
    RoughParams p;
    p.stepdown_mm = 0.6;
    p.allowance_mm = 0.1;
    p.stepover_mm = 0.9;
    p.top_z_mm = 0.2;
    const std::vector<Pass> passes = roughing_passes(drop, boundary, p);
    REQUIRE(!passes.empty());
    const double h = boundary.height();
    const int lines = static_cast<int>(std::ceil(h / p.stepover_mm - 1e-9)) + 1;
    std::size_t checked = 0;
    const double bottom = drop.floor_z() + p.allowance_mm;
    for (int layer = 1; p.top_z_mm - (layer - 1) * p.stepdown_mm > bottom; ++layer) {
        const double z = std::max(bottom, p.top_z_mm - layer * p.stepdown_mm);
        for (int k = 0; k < lines; ++k) {
            const double y = h * k / (lines - 1);
            for (int c = 0; c < relief.cols(); ++c) {
                const double x = relief.x_of(c);
                if (!(drop.at(x, y) + p.allowance_mm <= z))
                    continue;
                bool covered = false;
                for (const Pass& pass : passes) {
                    const Vec3 a = pass.points.front(), b = pass.points.back();
                    if (a.y == y && std::fabs(a.z - z) < 1e-9 && std::min(a.x, b.x) <= x &&
                        x <= std::max(a.x, b.x))
                        covered = true;
                }
                INFO("x " << x << " y " << y << " z " << z);
                REQUIRE(covered);
                ++checked;
            }
        }
    }
    CHECK(checked > 100);
}
