#include "basso/core/error.hpp"
#include "basso/gcode/parser.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

using namespace basso;
using namespace basso::gcode;

namespace {

std::string error_of(const std::string& text)
{
    try {
        parse_program(text, "p.nc");
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

void check_point(const Vec3& p, double x, double y, double z)
{
    CHECK(p.x == Approx(x).margin(1e-9));
    CHECK(p.y == Approx(y).margin(1e-9));
    CHECK(p.z == Approx(z).margin(1e-9));
}

} // namespace

TEST_CASE("modal state: units, distance mode, feed and spindle carry over")
{
    const Program p =
        parse_program("%\nN10 G21 G90 (mm)\nG0 X1 Y2 ; rapid\nS12000 M3\n"
                      "G1 Z-1 F100\nX5\nG91 X1 Y-1\nG20 X1\nG90 G0 Z0.5\nM5\nG1 X0 Y0\nM30\n"
                      "G1 X99\n%\n",
                      "p.nc");
    REQUIRE(p.motions.size() == 7);
    CHECK(p.motions[0].kind == MotionKind::rapid);
    CHECK_FALSE(p.motions[0].spindle_on);
    check_point(p.motions[0].end, 1, 2, 0);
    CHECK(p.motions[1].kind == MotionKind::feed);
    CHECK(p.motions[1].spindle_on);
    CHECK(p.motions[1].spindle_rpm == 12000);
    CHECK(p.motions[1].line == 5);
    check_point(p.motions[2].end, 5, 2, -1);
    CHECK(p.motions[2].feed == 100);
    check_point(p.motions[3].end, 6, 1, -1);
    check_point(p.motions[4].end, 6 + 25.4, 1, -1); // G20 incremental X1
    CHECK(p.motions[4].feed == 100);                // feed is kept in mm/min
    check_point(p.motions[5].end, 6 + 25.4, 1, 0.5 * 25.4);
    CHECK_FALSE(p.motions[6].spindle_on);
    CHECK(p.uses_inches);
}

TEST_CASE("words may be run together and spaced out as controllers allow")
{
    const Program p = parse_program("G00G21G17G90G40G49G80\ng1x1.5y-2.f300\nG1 X 2 . 5\n", "p");
    REQUIRE(p.motions.size() == 2);
    check_point(p.motions[0].end, 1.5, -2, 0);
    check_point(p.motions[1].end, 2.5, -2, 0);
}

TEST_CASE("arcs: IJK and R forms in every plane, directions as LinuxCNC")
{
    SECTION("G17 quarter circles")
    {
        const Program p = parse_program("G0 X10 Y0\nG3 X0 Y10 I-10 J0 F100\nG2 X10 Y0 R10\n", "p");
        REQUIRE(p.motions.size() == 3);
        CHECK(std::fabs(arc_sweep(arc_curve(p.motions[1]))) == Approx(std::numbers::pi / 2));
        check_point(p.motions[1].centre, 0, 0, 0);
        CHECK(p.motions[2].clockwise);
        check_point(p.motions[2].centre, 0, 0, 0);
        CHECK(path_length(p.motions[1]) == Approx(5 * std::numbers::pi));
    }
    SECTION("negative R takes the long way round")
    {
        const Program p = parse_program("G0 X10 Y0\nG3 X0 Y10 R-10 F100\n", "p");
        check_point(p.motions[1].centre, 10, 10, 0);
        CHECK(std::fabs(arc_sweep(arc_curve(p.motions[1]))) == Approx(1.5 * std::numbers::pi));
    }
    SECTION("G18 G3 turns from Z towards X; G19 G3 from Y towards Z")
    {
        const Program p = parse_program("G18 G0 X10 Z0\nG3 X-10 Z0 I-10 K0 F100\n"
                                        "G19 G0 X0 Y10 Z0\nG3 Y-10 Z0 J-10 K0\n",
                                        "p");
        double lowest = 0.0, highest = 0.0;
        for (const Vec3& q : linearize(p.motions[1], 1e-3))
            lowest = std::min(lowest, q.z);
        CHECK(lowest == Approx(-10).margin(1e-3)); // passes below the centre
        for (const Vec3& q : linearize(p.motions[3], 1e-3))
            highest = std::max(highest, q.z);
        CHECK(highest == Approx(10).margin(1e-3));
    }
    SECTION("helix with turns, full circle, incremental and absolute centres")
    {
        const Program p = parse_program("G0 X5 Y0 Z0\nG2 X5 Y0 Z-3 I-5 J0 P3 F100\n"
                                        "G90.1 G3 X5 Y0 I0 J0\n",
                                        "p");
        CHECK(std::fabs(arc_sweep(arc_curve(p.motions[1]))) == Approx(6 * std::numbers::pi));
        CHECK(path_length(p.motions[1]) == Approx(std::hypot(30 * std::numbers::pi, 3.0)));
        CHECK(std::fabs(arc_sweep(arc_curve(p.motions[2]))) == Approx(2 * std::numbers::pi));
        const std::vector<Vec3> pts = linearize(p.motions[1], 1e-3);
        for (const Vec3& q : pts)
            CHECK(std::hypot(q.x, q.y) == Approx(5).margin(1e-9));
    }
}

TEST_CASE("linearised arcs stay within the tolerance")
{
    const Program p = parse_program("G0 X20 Y0\nG3 X-20 Y0 I-20 J0 F100\n", "p");
    const std::vector<Vec3> pts = linearize(p.motions[1], 1e-3);
    Vec3 previous = p.motions[1].start;
    for (const Vec3& q : pts) {
        const double mx = 0.5 * (previous.x + q.x), my = 0.5 * (previous.y + q.y);
        CHECK(20 - std::hypot(mx, my) <= 1e-3 + 1e-12);
        previous = q;
    }
}

TEST_CASE("G5 splines: LinuxCNC control points and tangent continuation")
{
    const Program p =
        parse_program("G0 X0 Y1\nG0 Y0\nG5 X10 Y0 I2 J3 P-2 Q3 F100\nG5 X20 Y0 P-2 Q-3\n", "p");
    REQUIRE(p.motions.size() == 4);
    check_point(p.motions[2].control1, 2, 3, 0);
    check_point(p.motions[2].control2, 8, 3, 0);
    check_point(p.motions[3].control1, 12, -3, 0); // mirrors the previous second control point
    const std::vector<Vec3> pts = linearize(p.motions[2], 1e-4);
    double top = 0.0;
    for (const Vec3& q : pts)
        top = std::max(top, q.y);
    CHECK(top == Approx(0.75 * 3).margin(1e-4)); // Bezier y(1/2) = 3/4 * 3
    CHECK(path_length(p.motions[2]) > 10.0);
}

TEST_CASE("dwell, G64 P, coolant, tool change, machine retracts")
{
    const Program p = parse_program("G64 P0.01\nG04 P3\nM8\nT2 M6\nG0 Z5\nG1 Z-1 F100\n"
                                    "G53 G0 Z-2\nG28 G91 Z0\nM9 M2\n",
                                    "p");
    REQUIRE(p.motions.size() == 4);
    CHECK(p.motions[0].kind == MotionKind::dwell);
    CHECK(p.motions[0].dwell_s == 3);
    CHECK(p.motions[1].tool == 2);
    CHECK(p.motions[3].kind == MotionKind::rapid);
    check_point(p.motions[3].end, 0, 0, 5); // retract to the highest Z so far
    CHECK(p.machine_moves.size() == 2);
    CHECK(p.tool_changes == 1);
}

TEST_CASE("errors name the line and the word")
{
    CHECK(error_of("G0 X1\nG38.2 Z-5\n") == "p.nc:line 2: unsupported word G38.2");
    CHECK(error_of("G1 X1\n") == "p.nc:line 1: G1 with no feed rate (F) set");
    CHECK(error_of("G1 X1 F0\n") == "p.nc:line 1: feed rate must be > 0 (F0)");
    CHECK(error_of("\n\nG0 X1 A3\n") ==
          "p.nc:line 3: A3 turns a rotary axis: basso simulates three axes (X Y Z)");
    CHECK(error_of("G0 Xu\n").find("line 1: word X has no number (found 'u')") !=
          std::string::npos);
    CHECK(error_of("G0 X#<depth>\n") ==
          "p.nc:line 1: unknown parameter #<depth> read before it was set");
    CHECK(error_of("(unclosed\n") == "p.nc:line 1: comment '(' is not closed on this line");
    CHECK(error_of("G0 G1 X1 F1\n").find("two words of one modal group") != std::string::npos);
    CHECK(error_of("G0 X1 X2\n").find("appears twice") != std::string::npos);
    CHECK(error_of("F100\nG2 X1 Y0 I0 J0\n") ==
          "p.nc:line 2: zero-radius arc (G2 centre is its start)");
    CHECK(error_of("F100\nG2 X1 R0\n").find("zero-radius arc") != std::string::npos);
    CHECK(error_of("F100\nG2 X10 R1\n").find("shorter than half") != std::string::npos);
    CHECK(error_of("F100\nG2 X10 I1\n").find("not on the circle") != std::string::npos);
    CHECK(error_of("G0 X100000000000000000000000000000\n").find("out of range") !=
          std::string::npos);
    CHECK(error_of("F100\nG2 X0 I1 P1000000000\n").find("P (turns)") != std::string::npos);
    CHECK(error_of("G80\nX1\n").find("no motion mode") != std::string::npos);
    CHECK(error_of("G18 F1\nG5 X1 I1 J1 P1 Q1\n").find("XY plane") != std::string::npos);
    CHECK(error_of("F1\nG5 X1 P1 Q1\n").find("must follow another G5") != std::string::npos);
    CHECK(error_of("G0 X1 I1\n").find("word I1 has no command") != std::string::npos);
    CHECK(error_of("M98 P1\n") == "p.nc:line 1: M98 P1: no subprogram O1 in the program");
    CHECK(error_of("G0 X1 M98 P1\n") == "p.nc:line 1: unsupported word M98");
    CHECK(error_of("G1 X1e3 F1\n") == "p.nc:line 1: unsupported word E3");
    CHECK(error_of("G4 P-1\n").find("dwell out of range") != std::string::npos);
}
