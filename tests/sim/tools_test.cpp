// Multi-tool programs, tool lengths and stock placement: each against the
// same cut made another way (one tool at a time, a program moved by hand).
#include "basso/sim/simulate.hpp"

#include "basso/gcode/interp.hpp"
#include "sim_fixtures.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <string>

using namespace basso;
using namespace basso::sim;
using basso::test::stock_spec;

namespace {

// Random grooves and arcs with tool `tool` at random depths (seeded).
std::string grooves(std::mt19937& rng, int count)
{
    std::uniform_real_distribution<double> x(2, 28), y(2, 18), z(-3, -0.2);
    std::string out;
    char line[160];
    for (int i = 0; i < count; ++i) {
        std::snprintf(line, sizeof line, "G0 X%.3f Y%.3f\nG1 Z%.3f\nG1 X%.3f Y%.3f\n", x(rng),
                      y(rng), z(rng), x(rng), y(rng));
        out += line;
        std::snprintf(line, sizeof line, "G2 X[#<_x> + 2] I1 J0\nG0 Z2\n");
        out += line;
    }
    return out;
}

double max_difference(const HeightField& a, const HeightField& b)
{
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        worst = std::max(worst, std::abs(double(a.heights()[i]) - double(b.heights()[i])));
    return worst;
}

} // namespace

TEST_CASE("a two-tool program cuts as its two halves simulated one after the other")
{
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
        std::mt19937 rng(seed);
        const std::string rough = grooves(rng, 6), finish = grooves(rng, 6);
        const std::string header = "G21 G90 F500 S10000 M3\n";
        const gcode::Program both = gcode::interpret(
            header + "T1 M6\nG0 Z2\n" + rough + "T2 M6\n" + finish + "M2\n", "p.nc");
        const StockSpec stock = stock_spec(30, 20, 5, 0.1);
        SimOptions options;
        options.tools = {{1, tool::Cutter::flat(4.0)}, {2, tool::Cutter::ball(1.0)}};
        const SimResult r = simulate(both, tool::Cutter::flat(9.0), stock, options);

        const gcode::Program first = gcode::interpret(header + "G0 Z2\n" + rough + "M2\n", "p.nc");
        const gcode::Program second =
            gcode::interpret(header + "G0 Z2\n" + finish + "M2\n", "p.nc");
        const SimResult a = simulate(first, tool::Cutter::flat(4.0), stock);
        SimOptions then;
        then.start = &a.cut;
        const SimResult b = simulate(second, tool::Cutter::ball(1.0), stock, then);
        INFO("seed " << seed);
        CHECK(max_difference(r.cut, b.cut) <= 1e-6);
        REQUIRE(r.stats.tools.size() == 2);
        CHECK(r.stats.tools[0].tool == 1);
        CHECK(r.stats.tools[0].cutter == "flat:4");
        CHECK(r.stats.tools[0].removed_mm3 == Approx(a.stats.removed_mm3).epsilon(1e-6));
        CHECK(r.stats.tools[1].removed_mm3 == Approx(b.stats.removed_mm3).epsilon(1e-6));
        CHECK(r.stats.removed_mm3 ==
              Approx(a.stats.removed_mm3 + b.stats.removed_mm3).epsilon(1e-6));
        CHECK(r.stats.warning_counts[static_cast<int>(WarningKind::tool_change)] == 0);
    }
}

TEST_CASE("the tip is the controlled point less the tool's length")
{
    gcode::InterpOptions o;
    o.tools = gcode::read_tool_table("T1 Z25 D2\n", "t.tbl");
    // With G43 the program's Z is the tip's; without it the tip is 25 mm lower.
    const gcode::Program with = gcode::interpret(
        "G21 F100 S1000 M3\nT1 M6 G43\nG0 X2 Y5 Z1\nG1 Z-1\nG1 X8\nG0 Z5\n", "p.nc", o);
    const SimResult r = simulate(with, tool::Cutter::flat(2.0), stock_spec(10, 10, 5, 0.1));
    CHECK(r.cut.at(50, 50) == Approx(-1));
    CHECK(r.stats.lowest_z == Approx(-1));
    const gcode::Program without = gcode::interpret(
        "G21 F100 S1000 M3\nT1 M6\nG0 X2 Y5 Z26\nG1 Z23\nG1 X8\nG0 Z30\n", "p.nc", o);
    const SimResult r2 = simulate(without, tool::Cutter::flat(2.0), stock_spec(10, 10, 5, 0.1));
    CHECK(r2.cut.at(50, 50) == Approx(-2));
}

TEST_CASE("a stock placed at an origin cuts as the program moved to X0 Y0 Z0")
{
    std::mt19937 rng(7);
    const std::string body = grooves(rng, 5);
    const std::string header = "G21 G90 F500 S10000 M3\nG0 Z2\n";
    const gcode::Program here = gcode::interpret(header + body + "M2\n", "p.nc");
    // The same moves 15 mm west, 10 mm south and 3 mm up.
    gcode::Program there = here;
    const auto move = [](Vec3& p) { p = {p.x - 15, p.y - 10, p.z + 3}; };
    for (gcode::Motion& m : there.motions)
        for (Vec3* p : {&m.start, &m.end, &m.centre, &m.control1, &m.control2})
            move(*p);
    const StockSpec stock = stock_spec(30, 20, 5, 0.1);
    const SimResult a = simulate(here, tool::Cutter::ball(2.0), stock);
    SimOptions placed;
    placed.stock_origin = {-15, -10, 3};
    const SimResult b = simulate(there, tool::Cutter::ball(2.0), stock, placed);
    CHECK(max_difference(a.cut, b.cut) <= 1e-5);
    CHECK(b.stats.lowest_z == Approx(a.stats.lowest_z + 3));
    CHECK(a.stats.removed_mm3 == Approx(b.stats.removed_mm3).epsilon(1e-5));
}
