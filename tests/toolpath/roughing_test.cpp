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
    p.sample_mm = 0.5;    // a cell apart: cells entering the rim between samples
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
