// The bull nose's own paths: its offsets (the torus root) where |v| is just
// past the flat centre and the slope is small (G is flat there), and the
// per-line offset bounds of its chains (needed_row) and the cells left out of
// them (excluded_middle), checked against a brute-force sweep and against
// every segment's whole footprint.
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
                    const double exact = test::brute_force_lowest(cutter, s, x, b + dv, 40000);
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
                CHECK(test::check_same_as_whole_footprints(program, cutter, stock) > 1000);
            }
}

namespace {

// A random bull program on an 8 x 6 mm stock: polylines along Y (either
// way), diagonal or near Y, of one-cell and longer moves over slopes that
// keep their sign for a while and then turn (falling and rising chains,
// valleys and ridges), now and then a plunge or a lift in the chain: the
// chains whose rows run across the moves (Sweeper::excluded_middle).
std::string random_cross_program(std::mt19937& rng)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::string text = "G21 G90 G17\nG0 Z3\nM3 S10000\nF1000\n";
    char line[96];
    for (int p = 0; p < 5; ++p) {
        double x = 1.0 + 6.0 * unit(rng), y = 1.0 + 4.0 * unit(rng), z = -1.0 - unit(rng);
        const double kind = unit(rng);
        double heading = unit(rng) < 0.5 ? 1.5707963267948966 : -1.5707963267948966;
        if (kind < 0.35)
            heading = 6.283185307179586 * unit(rng); // diagonal
        else if (kind < 0.5)
            heading += 0.05 * (unit(rng) - 0.5); // near Y
        std::snprintf(line, sizeof line, "G0 X%.4f Y%.4f\nG1 Z%.4f\n", x, y, z);
        text += line;
        double slope = 1.2 * (unit(rng) - 0.5);
        for (int i = 0; i < 60; ++i) {
            const double step = unit(rng) < 0.7 ? 0.05 : 0.1 + 1.2 * unit(rng);
            if (unit(rng) < 0.1)
                slope = unit(rng) < 0.2 ? 0.0 : 1.6 * (unit(rng) - 0.5);
            double nx = x + step * std::cos(heading), ny = y + step * std::sin(heading);
            if (nx < 0.3 || nx > 7.7 || ny < 0.3 || ny > 5.7) {
                heading += 3.141592653589793;
                continue;
            }
            const double nz = std::clamp(z + slope * step, -2.8, 0.2);
            if (unit(rng) < 0.03) { // a plunge or lift at this point
                std::snprintf(line, sizeof line, "G1 Z%.4f\n", z - 0.3 * unit(rng));
                text += line;
            }
            std::snprintf(line, sizeof line, "G1 X%.4f Y%.4f Z%.4f\n", nx, ny, nz);
            text += line;
            x = nx;
            y = ny;
            z = nz;
        }
        text += "G0 Z3\n";
    }
    return text + "M5\nM30\n";
}

} // namespace

TEST_CASE("a bull's chains across the rows sweep the same surface as every whole footprint",
          "[bull][chain]")
{
    std::mt19937 rng(77);
    const StockSpec stock = test::stock_spec(8, 6, 3, 0.05);
    int program_number = 0;
    for (const tool::Cutter& cutter :
         {tool::Cutter::bull(3.175, 0.5), tool::Cutter::bull(2.0, 0.8)})
        for (int trial = 0; trial < 6; ++trial, ++program_number) {
            const std::string text = random_cross_program(rng);
            INFO(cutter.describe() << ", program " << program_number << ":\n" << text);
            const gcode::Program program = gcode::parse_program(text, "cross.nc");
            CHECK(test::check_same_as_whole_footprints(program, cutter, stock) > 1000);
        }
}

TEST_CASE("excluded_middle leaves out only cells whose minimum is at a shared end", "[bull]")
{
    // Random chained pairs along Y and diagonal: every cell it leaves out of
    // needed_row's range has its clamped minimum at a shared end (lowest_tip
    // there equals the tool standing at that end), and the next segment cuts
    // the end's cells as low. (Whether the next one sweeps them is the chain
    // test's above: the whole surface.)
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const tool::Cutter& cutter :
         {tool::Cutter::bull(3.175, 0.5), tool::Cutter::bull(2.0, 0.8)}) {
        const Sweeper sweeper(cutter);
        const double r = cutter.radius();
        int left_out = 0;
        for (int trial = 0; trial < 400; ++trial) {
            double heading = unit(rng) < 0.5 ? 1.5707963267948966 : -1.5707963267948966;
            if (unit(rng) < 0.5)
                heading = 6.283185307179586 * unit(rng);
            const double length = unit(rng) < 0.5 ? 0.05 : 0.1 + 2.0 * unit(rng);
            const double slope = 1.6 * (unit(rng) - 0.5);
            const Segment s{0.0,
                            0.0,
                            0.0,
                            length * std::cos(heading),
                            length * std::sin(heading),
                            slope * length,
                            0};
            const double turn = unit(rng) < 0.5 ? 0.0 : 0.6 * (unit(rng) - 0.5);
            const double next_slope = unit(rng) < 0.6 ? slope : 1.6 * (unit(rng) - 0.5);
            const double next_length = unit(rng) < 0.5 ? 0.05 : 1.0;
            Segment t{s.x1,
                      s.y1,
                      s.z1,
                      s.x1 + next_length * std::cos(heading + turn),
                      s.y1 + next_length * std::sin(heading + turn),
                      0.0,
                      0};
            t.z1 = s.z1 + next_slope * next_length;
            const bool plunge = unit(rng) < 0.1;
            if (plunge) {
                t.x1 = t.x0;
                t.y1 = t.y0;
                t.z1 = t.z0 - 0.5;
            }
            const Sweeper::Frame f = sweeper.prepare(s), n = sweeper.prepare(t);
            Sweeper::Links links;
            links.start_shared = unit(rng) < 0.8;
            links.end_shared = unit(rng) < 0.8;
            links.next = links.end_shared && !plunge ? &n : nullptr;
            const auto at = [&](const Segment& g, double z, double x, double y) {
                // (lowest_tip's cells at the disc's edge may be a rounding past it)
                return z + cutter.height_at(std::min(std::hypot(x - g.x0, y - g.y0), r));
            };
            for (double y = -r - 0.5; y <= r + 2.5; y += 0.0371) {
                double lo, hi;
                if (!sweeper.needed_row(f, links, y, lo, hi))
                    continue;
                double k_lo = lo, k_hi = hi, m_lo = 0.0, m_hi = 0.0;
                const bool middle = sweeper.excluded_middle(f, links, y, k_lo, k_hi, m_lo, m_hi);
                REQUIRE(k_lo >= lo);
                REQUIRE(k_hi <= hi);
                for (double x = lo; x <= hi; x += 0.0173) {
                    const bool kept = x >= k_lo && x <= k_hi && !(middle && x >= m_lo && x <= m_hi);
                    if (kept)
                        continue;
                    const double z = sweeper.lowest_tip(f, x, y);
                    if (std::isinf(z))
                        continue; // at the footprint's very edge: out of reach after all
                    ++left_out;
                    const double z_start = at(s, s.z0, x, y);
                    const Segment end{s.x1, s.y1, s.z1, s.x1, s.y1, s.z1, 0};
                    const double z_end = at(end, s.z1, x, y);
                    INFO("heading " << heading << ", length " << length << ", slope " << slope
                                    << ", x " << x << ", y " << y);
                    const bool at_start = links.start_shared && std::abs(z - z_start) <= 1e-6;
                    const bool at_end = links.end_shared && std::abs(z - z_end) <= 1e-6;
                    INFO("z " << z << ", at the start " << z_start << ", at the end " << z_end
                              << ", kept " << k_lo << " to " << k_hi << ", middle " << middle << " "
                              << m_lo << " to " << m_hi << ", next slope " << n.slope);
                    REQUIRE((at_start || at_end));
                    if (at_end && !at_start && links.next) // the next one cuts it as low
                        CHECK(sweeper.lowest_tip(n, x, y) <= z + 1e-9);
                }
            }
        }
        CHECK(left_out > 10000);
    }
}
