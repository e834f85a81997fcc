// The bull nose's own paths: its offsets (the torus root) where |v| is just
// past the flat centre and the slope is small (G is flat there), checked
// against a brute-force sweep.
#include "basso/sim/simulate.hpp"
#include "basso/sim/sweep.hpp"

#include "sim_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace basso;
using namespace basso::sim;

namespace {

// min over s of z(s) + t(|q - xy(s)|), sampled at `samples` points.
double brute_force(const tool::Cutter& cutter, const Segment& s, double qx, double qy, int samples)
{
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= samples; ++i) {
        const double t = static_cast<double>(i) / samples;
        const double x = s.x0 + (s.x1 - s.x0) * t, y = s.y0 + (s.y1 - s.y0) * t;
        const double z = s.z0 + (s.z1 - s.z0) * t;
        const double d = std::hypot(qx - x, qy - y);
        if (d <= cutter.radius())
            best = std::min(best, z + cutter.height_at(d));
    }
    return best;
}

} // namespace

TEST_CASE("a bull's lowest tip where |v| is just past the flat centre, small slopes", "[bull]")
{
    // b = 1.0875: G(u) is nearly flat from u = (v - b) / a up to its root.
    const tool::Cutter cutter = tool::Cutter::bull(3.175, 0.5);
    const Sweeper sweeper(cutter);
    const double b = cutter.radius() - 0.5;
    int checked = 0;
    for (const double m : {1e-4, 3.45e-3, 1e-3, 3e-3, 1e-2, 0.05})
        for (const double sign : {-1.0, 1.0})
            for (const double dv : {1e-5, 7e-4, 1.5e-3, 3e-3, 1e-2, 3e-2}) {
                const Segment s{0.0, 0.0, -1.0, 2.0, 0.0, -1.0 + sign * m * 2.0, 0};
                const Sweeper::Frame f = Sweeper::frame(s);
                std::vector<double> row(41);
                sweeper.lowest_tips_row(f, b + dv, -1.0, 0.1, 41, row.data());
                for (int i = 0; i < 41; ++i) {
                    const double x = -1.0 + 0.1 * i;
                    const double exact = brute_force(cutter, s, x, b + dv, 40000);
                    INFO("slope " << sign * m << ", v = b + " << dv << ", x " << x);
                    CHECK(sweeper.lowest_tip(f, x, b + dv) == Approx(exact).margin(1e-7));
                    CHECK(row[static_cast<std::size_t>(i)] == Approx(exact).margin(1e-7));
                    ++checked;
                }
            }
    CHECK(checked == 6 * 2 * 6 * 41);
}
