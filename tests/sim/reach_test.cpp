// A segment sweeps only the cells within its reach of the highest material
// (Sweeper::reach): the surface must be the one every segment's whole disc
// gives (SimOptions::whole_footprints), cell by cell, for the cutters whose
// shank is much wider than the part that cuts (tapered ball, V-bit).
#include "basso/sim/simulate.hpp"
#include "basso/sim/sweep.hpp"

#include "sim_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

using namespace basso;
using namespace basso::sim;

using basso::test::stock_spec;

namespace {

std::vector<tool::Cutter> wide_cutters()
{
    return {tool::Cutter::tapered_ball(0.5, 10.0, 6.35), tool::Cutter::tapered_ball(1.0, 20.0, 3.0),
            tool::Cutter::vbit(6.0, 60.0), tool::Cutter::vbit(3.0, 90.0, 0.4)};
}

std::string fmt(const char* format, double a, double b, double c)
{
    char line[128];
    std::snprintf(line, sizeof line, format, a, b, c);
    return line;
}

// Random polylines of G1 moves (short and long, level and sloped) on a
// 12 x 10 mm stock with their Z in [z_lo, z_hi], rapids between them.
std::string random_program(std::mt19937& rng, double z_lo, double z_hi)
{
    std::uniform_real_distribution<double> ux(1.0, 11.0), uy(1.0, 9.0), uz(z_lo, z_hi),
        unit(0.0, 1.0), angle(0.0, 6.283185307179586);
    std::string text = "G21 G90 G17\nG0 Z5\nM3 S10000\nF1000\n";
    for (int p = 0; p < 5; ++p) {
        double x = ux(rng), y = uy(rng), z = uz(rng);
        text += fmt("G0 X%.4f Y%.4f Z5\n", x, y, 0) + fmt("G1 Z%.4f\n", z, 0, 0);
        const double heading = angle(rng);
        const int moves = 10 + static_cast<int>(unit(rng) * 30);
        for (int i = 0; i < moves; ++i) {
            const double step = unit(rng) < 0.6 ? 0.02 + 0.1 * unit(rng) : 0.2 + 1.5 * unit(rng);
            const double dir = heading + 0.8 * (unit(rng) - 0.5);
            const double nx = std::clamp(x + step * std::cos(dir), 0.5, 11.5);
            const double ny = std::clamp(y + step * std::sin(dir), 0.5, 9.5);
            const double nz = unit(rng) < 0.3 ? z : uz(rng);
            text += fmt("G1 X%.4f Y%.4f Z%.4f\n", nx, ny, nz);
            x = nx;
            y = ny;
            z = nz;
        }
        text += "G0 Z5\n";
    }
    text += "M5\nM30\n";
    return text;
}

// Fast against whole footprints, cell by cell: heights, and owners but for ties.
void compare(const gcode::Program& program, const tool::Cutter& cutter, const StockSpec& stock,
             const HeightField* start)
{
    SimOptions fast_options, whole;
    fast_options.start = start;
    whole.start = start;
    whole.whole_footprints = true;
    const SimResult fast = simulate(program, cutter, stock, fast_options);
    const SimResult reference = simulate(program, cutter, stock, whole);
    CHECK(test::check_same_cut(program, cutter, stock, fast, reference) > 0);
}

} // namespace

TEST_CASE("reach is the largest radius where the profile is within a depth", "[reach]")
{
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<tool::Cutter> cutters = wide_cutters();
    cutters.push_back(tool::Cutter::flat(2.0));
    cutters.push_back(tool::Cutter::ball(3.0));
    cutters.push_back(tool::Cutter::bull(4.0, 1.0));
    for (const tool::Cutter& cutter : cutters) {
        INFO(cutter.describe());
        const Sweeper sweeper(cutter);
        const double r = cutter.radius();
        CHECK(sweeper.reach(-1e-9) < 0.0);
        CHECK(sweeper.reach(cutter.profile_height() + 1e-9) == r);
        for (int trial = 0; trial < 200; ++trial) {
            const double depth = 1.2 * cutter.profile_height() * unit(rng);
            const double rho = sweeper.reach(depth);
            INFO("depth " << depth << ", reach " << rho);
            REQUIRE(rho >= 0.0);
            REQUIRE(rho <= r);
            CHECK(cutter.height_at(rho) <= depth + 1e-12);
            if (rho < r)
                CHECK(cutter.height_at(std::min(r, rho + 1e-9)) > depth);
        }
    }
}

TEST_CASE("segments within reach sweep the surface of whole discs: fresh stock, several depths",
          "[reach]")
{
    std::mt19937 rng(2027);
    const StockSpec stock = stock_spec(12, 10, 5, 0.05);
    // Shallow, middle and deep (the whole radius of the small tools reaches
    // the top: material above the move's reach), and a part above the stock.
    const double depths[][2] = {{-0.3, 0.1}, {-1.5, -0.2}, {-4.5, -3.2}, {-3.0, 0.3}};
    for (const tool::Cutter& cutter : wide_cutters()) {
        for (const auto& range : depths) {
            const std::string text = random_program(rng, range[0], range[1]);
            INFO(cutter.describe() << ", Z in [" << range[0] << ", " << range[1] << "]:\n" << text);
            compare(gcode::parse_program(text, "random.nc"), cutter, stock, nullptr);
        }
    }
}

TEST_CASE("segments within reach sweep the surface of whole discs: from an earlier cut", "[reach]")
{
    std::mt19937 rng(909);
    const StockSpec stock = stock_spec(12, 10, 5, 0.05);
    // An earlier cut whose top is below Z 0 and lower towards +Y (every band
    // of rows has its own highest cell), a plateau at that top with pits.
    HeightField start = make_stock_map(stock);
    for (int row = 0; row < start.rows(); ++row) {
        for (int col = 0; col < start.cols(); ++col) {
            const double x = (col + 0.5) * stock.pixel, y = start.y_of(row);
            const double plateau = -1.0 - 0.04 * y;
            const double pit = std::max(0.0, 0.8 * std::sin(1.3 * x) * std::cos(0.9 * y));
            start.at(row, col) = static_cast<float>(plateau - pit);
        }
    }
    const double depths[][2] = {{-1.6, -0.9}, {-2.5, -1.2}, {-4.8, -4.0}, {-2.0, 0.0}};
    for (const tool::Cutter& cutter : wide_cutters()) {
        for (const auto& range : depths) {
            const std::string text = random_program(rng, range[0], range[1]);
            INFO(cutter.describe() << ", Z in [" << range[0] << ", " << range[1] << "]:\n" << text);
            compare(gcode::parse_program(text, "random.nc"), cutter, stock, &start);
        }
    }
}
