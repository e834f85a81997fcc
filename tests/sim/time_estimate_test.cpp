// The one time estimate (sim/time_estimate.hpp) on programs whose time can be
// worked out by hand: trapezoid and triangle speed profiles, a corner at the
// junction-deviation speed, an arc by its true length; and the G-code
// header's figure equals the estimate of the program as written.
#include "basso/sim/time_estimate.hpp"

#include "basso/core/error.hpp"
#include "basso/gcode/post.hpp"
#include "basso/gcode/writer.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace basso;
using namespace basso::sim;

namespace {

TimeOptions machine(double accel)
{
    TimeOptions o;
    o.rapid_mm_min = 6000;
    o.acceleration_mm_s2 = accel;
    o.junction_deviation_mm = 0.01;
    return o;
}

TimeEstimate estimate(const std::string& text, const TimeOptions& options)
{
    return estimate_time(gcode::parse_program(text, "t"), options);
}

} // namespace

TEST_CASE("time: a long straight move accelerates, cruises and brakes (a trapezoid)")
{
    // 100 mm at F6000 = 100 mm/s, a = 500 mm/s^2: 0.2 s and 10 mm to reach the
    // feed, the same to stop, 80 mm of cruise at 100 mm/s.
    const TimeEstimate t = estimate("G1 X100 F6000\n", machine(500));
    CHECK(t.feed_s == Approx(1.0));
    CHECK(t.feed_mm == Approx(100));
    CHECK(t.accelerated_s == Approx(0.2 + 0.8 + 0.2).epsilon(1e-12));
}

TEST_CASE("time: a move too short to reach the feed is a triangle")
{
    // 10 mm: half to accelerate, half to brake; peak sqrt(a L) < 100 mm/s,
    // time 2 sqrt(L / a).
    const TimeEstimate t = estimate("G1 X10 F6000\n", machine(500));
    CHECK(std::sqrt(500.0 * 10.0) < 100.0);
    CHECK(t.accelerated_s == Approx(2 * std::sqrt(10.0 / 500.0)).epsilon(1e-12));
}

TEST_CASE("time: a 90 degree corner is taken at the junction-deviation speed")
{
    // GRBL: v = sqrt(a d sin(phi / 2) / (1 - sin(phi / 2))) with phi the angle
    // between the moves' directions (180 deg straight on): 90 deg here.
    const double a = 500, d = 0.01, vmax = 100, len = 100;
    const double s = std::sin(std::numbers::pi / 4);
    const double vj = std::sqrt(a * d * s / (1 - s));
    CHECK(vj == Approx(3.4743).epsilon(1e-4));
    // Each leg: 0 -> vmax -> vj (or back), the rest at vmax.
    const double up = vmax * vmax / (2 * a), down = (vmax * vmax - vj * vj) / (2 * a);
    const double leg = vmax / a + (vmax - vj) / a + (len - up - down) / vmax;
    const TimeEstimate t = estimate("G1 X100 F6000\nG1 Y100\n", machine(a));
    CHECK(t.accelerated_s == Approx(2 * leg).epsilon(1e-12));
    // Straight on there is no slow-down: one trapezoid over 200 mm.
    const TimeEstimate straight = estimate("G1 X100 F6000\nG1 X200\n", machine(a));
    CHECK(straight.accelerated_s == Approx(0.2 + 1.8 + 0.2).epsilon(1e-12));
    // A reversal stops.
    const TimeEstimate back = estimate("G1 X100 F6000\nG1 X0\n", machine(a));
    CHECK(back.accelerated_s == Approx(2 * 1.2).epsilon(1e-12));
}

TEST_CASE("time: an arc and a helix are timed over their true length")
{
    // A full circle of radius 10 from the origin at F600 = 10 mm/s: the
    // chords turn by 0.09 rad, so the junctions allow ~70 mm/s and only the
    // start and end ramps (10 / 500 s each, half of it lost) add to L / v.
    const double pi = std::numbers::pi, v = 10, a = 500;
    const TimeEstimate circle = estimate("G3 X0 Y0 I-10 J0 F600\n", machine(a));
    CHECK(circle.feed_mm == Approx(2 * pi * 10).epsilon(1e-12));
    CHECK(circle.accelerated_s == Approx(2 * pi * 10 / v + v / a).epsilon(1e-9));
    // Three turns down 3 mm: the length of the helix, not of its plan view.
    const TimeEstimate helix = estimate("G2 X0 Y0 Z-3 I-10 J0 P3 F600\n", machine(a));
    const double length = std::hypot(3 * 2 * pi * 10, 3.0);
    CHECK(helix.feed_mm == Approx(length).epsilon(1e-12));
    CHECK(helix.accelerated_s == Approx(length / v + v / a).epsilon(1e-9));
}

TEST_CASE("time: a dwell stops the machine and adds its seconds")
{
    const TimeEstimate t = estimate("G1 X100 F6000\nG4 P2\nG1 X200\n", machine(500));
    CHECK(t.dwell_s == 2);
    CHECK(t.accelerated_s == Approx(2 * 1.2 + 2).epsilon(1e-12));
}

TEST_CASE("time: machine limits must be positive, named in words")
{
    const gcode::Program p = gcode::parse_program("G1 X1 F100\n", "t");
    TimeOptions o;
    o.acceleration_mm_s2 = 0;
    CHECK_THROWS_WITH(estimate_time(p, o), Catch::Contains("acceleration"));
    o = TimeOptions();
    o.rapid_mm_min = -1;
    CHECK_THROWS_WITH(estimate_time(p, o), Catch::Contains("rapid rate"));
    o = TimeOptions();
    o.junction_deviation_mm = std::nan("");
    CHECK_THROWS_AS(estimate_time(p, o), InputError);
}

TEST_CASE("time: the G-code header's estimate is the estimate of the program as written")
{
    toolpath::Program program;
    program.tools = {{1, "flat:3", 3.0}};
    program.stock = {50, 50, 5};
    toolpath::Operation op{"finishing", {}};
    op.path.tool(1)
        .spindle(toolpath::SpindleDirection::clockwise, 10000)
        .rapid({0, 0, 5})
        .rapid({10, 10, 1})
        .feed_rate(300)
        .line({10, 10, -1})
        .feed_rate(1200)
        .line({40, 10, -1})
        .arc(Plane::xy, ArcDirection::counterclockwise, {40, 20, 0}, {40, 30, -1.5})
        .spline({10, 30, -1.5}, {-5, 5, 0}, {5, 5, 0})
        .rapid({10, 30, 5});
    program.operations.push_back(op);
    const gcode::Post post = gcode::parse_post("name = \"t\"\n", "t.toml", {});
    // What the CLI does: write, parse, estimate, write again with the figure.
    const auto first = gcode::write_gcode(program, post);
    const double seconds =
        estimate_time(gcode::parse_program(first.front().text, "t"), post.machine).accelerated_s;
    CHECK(seconds > 0);
    program.estimated_seconds = seconds;
    const auto second = gcode::write_gcode(program, post);
    const TimeEstimate simulated =
        estimate_time(gcode::parse_program(second.front().text, "t"), post.machine);
    CHECK(simulated.accelerated_s == seconds); // exactly: the header does not move the tool
    CHECK(second.front().text.find("estimated time: " + std::to_string(std::lround(seconds)) +
                                   " s") != std::string::npos);
}
