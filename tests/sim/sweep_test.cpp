#include "basso/sim/sweep.hpp"

#include "sim_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace basso;
using namespace basso::sim;

namespace {

std::vector<tool::Cutter> all_cutters()
{
    return {tool::Cutter::flat(3.0),
            tool::Cutter::ball(3.0),
            tool::Cutter::bull(4.0, 1.0),
            tool::Cutter::vbit(6.0, 60.0),
            tool::Cutter::vbit(6.0, 90.0, 1.0),
            tool::Cutter::tapered_ball(1.0, 10.0, 6.0)};
}

} // namespace

TEST_CASE("straight sweeps equal a brute-force sweep within 1 um, every cutter shape")
{
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> xy(-4.0, 4.0), z(-3.0, 0.0), unit(0.0, 1.0);
    for (const tool::Cutter& cutter : all_cutters()) {
        INFO(cutter.describe());
        const Sweeper sweeper(cutter);
        for (int trial = 0; trial < 40; ++trial) {
            Segment s{xy(rng), xy(rng), z(rng), xy(rng), xy(rng), z(rng), 0};
            if (trial % 5 == 0) // horizontal moves
                s.z1 = s.z0;
            if (trial % 7 == 0) // steep ramps and near-plunges
                s.x1 = s.x0 + 0.01 * unit(rng);
            const Sweeper::Frame f = Sweeper::frame(s);
            for (int k = 0; k < 10; ++k) {
                const double qx = xy(rng), qy = xy(rng);
                const double exact = sweeper.lowest_tip(f, qx, qy);
                const double sampled = test::brute_force_lowest(cutter, s, qx, qy, 100000);
                if (std::isinf(sampled)) {
                    // Sampling can miss a sliver at the footprint's edge; the exact
                    // sweep may reach it, but only near the edge.
                    continue;
                }
                REQUIRE(std::isfinite(exact));
                CHECK(exact <= sampled + 1e-9);
                CHECK(sampled - exact <= 1e-3);
            }
        }
    }
}

TEST_CASE("a plunge stamps the cutter's profile at its lowest point")
{
    const tool::Cutter ball = tool::Cutter::ball(4.0);
    const Sweeper sweeper(ball);
    const Sweeper::Frame f = Sweeper::frame({1, 1, 0, 1, 1, -2, 0});
    CHECK(sweeper.lowest_tip(f, 1, 1) == Approx(-2));
    CHECK(sweeper.lowest_tip(f, 2, 1) == Approx(-2 + ball.height_at(1)));
    CHECK(std::isinf(sweeper.lowest_tip(f, 3.1, 1)));
}

TEST_CASE("the footprint row covers every point the sweep reaches")
{
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> xy(-4.0, 4.0);
    const Sweeper sweeper(tool::Cutter::ball(3.0));
    for (int trial = 0; trial < 200; ++trial) {
        const Segment s{xy(rng), xy(rng), -1, xy(rng), xy(rng), -2, 0};
        const Sweeper::Frame f = Sweeper::frame(s);
        const double y = xy(rng);
        double lo = 0, hi = 0;
        const bool hit = sweeper.footprint_row(f, y, lo, hi);
        for (double x = -6; x <= 6; x += 0.01) {
            if (std::isfinite(sweeper.lowest_tip(f, x, y))) {
                REQUIRE(hit);
                CHECK(x >= lo - 1e-9);
                CHECK(x <= hi + 1e-9);
            }
        }
    }
}

TEST_CASE("the row kernel equals the point query")
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> xy(-4.0, 4.0), z(-3.0, 0.0);
    for (const tool::Cutter& cutter : all_cutters()) {
        const Sweeper sweeper(cutter);
        for (int trial = 0; trial < 50; ++trial) {
            Segment s{xy(rng), xy(rng), z(rng), xy(rng), xy(rng), z(rng), 0};
            if (trial % 4 == 0)
                s.z1 = s.z0;
            const Sweeper::Frame f = Sweeper::frame(s);
            const double y = xy(rng);
            std::vector<double> row(200);
            sweeper.lowest_tips_row(f, y, -5.0, 0.05, 200, row.data());
            for (int i = 0; i < 200; ++i) {
                const double point = sweeper.lowest_tip(f, -5.0 + i * 0.05, y);
                if (std::isinf(point))
                    CHECK(std::isinf(row[i]));
                else
                    CHECK(row[i] == Approx(point).margin(1e-12));
            }
        }
    }
}
