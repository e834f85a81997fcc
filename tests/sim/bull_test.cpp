// The bull nose's own paths: its offsets (the torus root) where |v| is just
// past the flat centre and the slope is small (G is flat there), and the
// per-line offset bounds of its chains (needed_row), checked against a
// brute-force sweep and against every segment's whole footprint.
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

// A raster of `passes` zigzag rows of moves `step` mm long over a wavy
// relief (slopes up and down), along X or Y, with one long move and a few
// moves far shorter than a cell in every row, as a relief job writes them.
std::string raster(double width, double height, int passes, double step, bool along_y)
{
    std::string text = "G21 G90 G17\nG0 Z3\nM3 S10000\nF1000\n";
    char line[96];
    const int moves = static_cast<int>(width / step);
    for (int r = 0; r < passes; ++r) {
        const double across = (r + 0.5) * height / passes;
        for (int i = 0; i <= moves; ++i) {
            const int k = r % 2 ? moves - i : i;
            double along = k * step;
            if (k % 17 == 5)
                along += 0.003; // a sub-cell move next
            if (k == moves / 2 + 1)
                continue; // one move of two steps
            const double z = -1.0 - 0.9 * std::sin(along * 0.9) * std::cos(across * 0.7);
            const double x = along_y ? across : along, y = along_y ? along : across;
            std::snprintf(line, sizeof line, "%s X%.4f Y%.4f Z%.4f\n",
                          r == 0 && i == 0 ? "G0" : "G1", x, y, z);
            text += line;
            if (r == 0 && i == 0)
                text += "G1 Z-1\n";
        }
    }
    return text + "G0 Z3\nM5\nM30\n";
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

TEST_CASE("a bull's raster chains sweep the same surface as every segment's whole footprint",
          "[bull][chain]")
{
    const StockSpec stock = test::stock_spec(8, 6, 3, 0.05);
    for (const tool::Cutter& cutter :
         {tool::Cutter::bull(3.175, 0.5), tool::Cutter::bull(2.0, 0.8)})
        for (const bool along_y : {false, true})
            for (const double step : {0.05, 0.13}) {
                const std::string text = raster(along_y ? 6 : 8, along_y ? 8 : 6, 9, step, along_y);
                INFO(cutter.describe() << (along_y ? " along Y" : " along X") << ", step " << step);
                const gcode::Program program = gcode::parse_program(text, "raster.nc");
                SimOptions whole;
                whole.whole_footprints = true;
                const SimResult fast = simulate(program, cutter, stock);
                const SimResult reference = simulate(program, cutter, stock, whole);
                CHECK(test::check_same_cut(program, cutter, stock, fast, reference) > 1000);
            }
}
