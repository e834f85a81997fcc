// Scallop height -> flat-ground stepover against brute force: the cusp of two
// tool profiles s apart, sampled finely across the cuts, for random heights
// and every shape that leaves a scallop.
#include "basso/core/error.hpp"
#include "basso/toolpath/scallop.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// Highest point of what two cuts s apart leave, sampled across them.
double brute_cusp(const tool::Cutter& c, double s)
{
    double top = 0.0;
    const int n = 4000;
    for (int k = 0; k <= n; ++k) {
        const double x = s * k / n;
        top = std::max(top, std::min(c.height_at(x), c.height_at(s - x)));
    }
    return top;
}

/// The largest s <= diameter with brute_cusp(s) <= h, by bisection.
double brute_stepover(const tool::Cutter& c, double h)
{
    double lo = 0.0, hi = c.diameter();
    if (brute_cusp(c, hi) <= h)
        return hi;
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (brute_cusp(c, mid) <= h ? lo : hi) = mid;
    }
    return lo;
}

} // namespace

TEST_CASE("stepover_for_scallop matches the brute-force cusp of two cuts", "[scallop]")
{
    const std::vector<tool::Cutter> cutters = {
        tool::Cutter::ball(3.175),          tool::Cutter::ball(6.0),
        tool::Cutter::bull(6.0, 1.0),       tool::Cutter::vbit(6.0, 60.0),
        tool::Cutter::vbit(6.0, 90.0, 0.5), tool::Cutter::tapered_ball(0.5, 10.0, 3.175),
    };
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> log_h(-4.0, 0.3); // 0.0001 .. 2 mm
    for (const auto& c : cutters) {
        for (int trial = 0; trial < 20; ++trial) {
            const double h = std::pow(10.0, log_h(rng));
            const double s = stepover_for_scallop(c, h);
            INFO(c.describe() << " h " << h << " s " << s);
            REQUIRE(s > 0.0);
            REQUIRE(s <= c.diameter());
            // The cusp it leaves is within h, and no wider spacing keeps it.
            CHECK(brute_cusp(c, s) <= h * (1.0 + 1e-9) + 1e-12);
            CHECK(s == Approx(brute_stepover(c, h)).epsilon(2e-3).margin(1e-6));
            if (s < c.diameter())
                CHECK(scallop_for_stepover(c, s) == Approx(h).epsilon(1e-9));
        }
    }
    // Ball in closed form.
    const auto ball = tool::Cutter::ball(6.0);
    CHECK(stepover_for_scallop(ball, 0.01) == Approx(2.0 * std::sqrt(2 * 3.0 * 0.01 - 1e-4)));
    // Bull: the flat plus the corner's chord.
    const auto bull = tool::Cutter::bull(6.0, 1.0);
    CHECK(stepover_for_scallop(bull, 0.01) == Approx(2.0 * (2.0 + std::sqrt(2 * 0.01 - 1e-4))));
}

TEST_CASE("stepover_for_scallop rejects a flat end mill and non-positive heights", "[scallop]")
{
    CHECK_THROWS_AS(stepover_for_scallop(tool::Cutter::flat(6.0), 0.01), InputError);
    CHECK_THROWS_AS(stepover_for_scallop(tool::Cutter::ball(6.0), 0.0), InputError);
    CHECK_THROWS_AS(stepover_for_scallop(tool::Cutter::ball(6.0), -0.1), InputError);
    CHECK_THROWS_AS(stepover_for_scallop(tool::Cutter::ball(6.0), std::nan("")), InputError);
    try {
        stepover_for_scallop(tool::Cutter::flat(6.0), 0.01);
    } catch (const InputError& e) {
        CHECK(e.source() == "scallop");
    }
}
