// The interpreter's own rules that rs274 cannot show (limits, options,
// messages); its motion is compared with rs274's in interp_rs274_test.cpp.
#include "basso/core/error.hpp"
#include "basso/gcode/interp.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace basso;
using namespace basso::gcode;

namespace {

std::string error_of(const std::string& text, const InterpOptions& options = {})
{
    try {
        interpret(text, "p.nc", options);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("an endless loop stops at the block limit with one line naming it")
{
    InterpOptions options;
    options.max_blocks = 1000;
    const std::string loop = "F100\no1 while [1]\nG91 G1 X1\no1 endwhile\nM2\n";
    CHECK(error_of(loop, options).find("stopped after 1000 blocks") != std::string::npos);
    CHECK(error_of(loop, options).find("--max-blocks") != std::string::npos);
    options.max_blocks = 100000;
    const Program p =
        interpret("F100\no1 repeat [300]\nG91 G1 X1\no1 endrepeat\nM2\n", "p.nc", options);
    CHECK(p.motions.size() == 300);
    CHECK(p.motions.back().end.x == Approx(300));
}

TEST_CASE("subroutine files come from the program's folder, then the subroutine path")
{
    test::TempDir dir;
    std::filesystem::create_directories(dir / "lib");
    test::write_file(dir / "lib" / "far.ngc", "o<far> sub\nG1 X#1 F100\no<far> endsub\n");
    test::write_file(dir / "near.ngc", "o<near> sub\nG1 Y#1 F100\no<far> call [#1]\no<near> "
                                       "endsub\n");
    const std::string program = "o<near> call [3]\nM2\n";
    const std::string path = (dir / "main.ngc").string();
    CHECK_THROWS_WITH(interpret(program, path),
                      Catch::Contains("subroutine o<far> is not defined in the program"));
    InterpOptions options;
    options.subroutine_path = {(dir / "lib").string()};
    const Program p = interpret(program, path, options);
    REQUIRE(p.motions.size() == 2);
    CHECK(p.motions[0].end.y == 3);
    CHECK(p.motions[1].end.x == 3);
    CHECK(p.motions[1].line == 2); // lines of the file the move is in
}

TEST_CASE("errors in a subroutine file name that file and its line")
{
    test::TempDir dir;
    test::write_file(dir / "bad.ngc", "o<bad> sub\nG1 X#<unset> F100\no<bad> endsub\n");
    CHECK_THROWS_WITH(interpret("G0 X1\no<bad> call\nM2\n", (dir / "main.ngc").string()),
                      Catch::EndsWith("bad.ngc:line 2: unknown parameter #<unset> read before "
                                      "it was set"));
}

TEST_CASE("program framing: % lines, O program numbers, M99 and M2 end it")
{
    CHECK(interpret("%\nO1000 (NAME)\nG0 X1\n%\nG0 X2\n", "p").motions.size() == 1);
    CHECK(interpret("O0000(NAME)\nG0 X1\nM99\nG0 X2\n", "p").motions.size() == 1);
    CHECK(interpret("G0 X1\nM30\nG0 X2 (not read)\nG38.2\n", "p").motions.size() == 1);
    CHECK(error_of("G0 X1\n%\n") ==
          "p.nc:line 2: '%' inside a program that did not open with a '%' line");
}

TEST_CASE("O-word errors say which word and what is missing")
{
    CHECK(error_of("o1 if [1]\nG0 X1\nM2\no1 else\n") == "no error"); // M2 comes first
    CHECK(error_of("o1 if [0]\nG0 X1\nM2\n") == "p.nc:line 1: O-word 'o1 if' without 'endif'");
    CHECK(error_of("o2 while [0]\nM2\n") == "p.nc:line 1: O-word 'o2 while' without 'endwhile'");
    CHECK(error_of("o<x> sub\nG0 X1\n") == "p.nc:line 1: O-word 'o<x> sub' without 'endsub'");
    CHECK(error_of("o3 return\n") == "p.nc:line 1: 'o3 return' outside a subroutine");
    CHECK(error_of("o4 frobnicate\n").find("unknown O-word command") != std::string::npos);
    CHECK(error_of("o5 if 1\n").find("needs a condition in [ ]") != std::string::npos);
    CHECK(error_of("o6 sub\no6 call\no6 endsub\no6 call\n").find("nested more than 10") !=
          std::string::npos);
    CHECK(error_of("M98 P5 L2\nM30\nO5\nG0 X1\n") == "p.nc:line 3: subprogram O5 has no M99");
}

TEST_CASE("expressions: messages for what LinuxCNC refuses")
{
    CHECK(error_of("G0 X[1 +]\n").find("expression has no number") != std::string::npos);
    CHECK(error_of("G0 X[2 ^ 3]\n").find("unknown operator") != std::string::npos);
    CHECK(error_of("G0 X[[-8] ** 0.5]\n").find("negative number to a non-integer power") !=
          std::string::npos);
    CHECK(error_of("G0 X[ACOS[2]]\n").find("out of range") != std::string::npos);
    CHECK(error_of("G0 X[ATAN[1]]\n").find("atan[y]/[x]") != std::string::npos);
    CHECK(error_of("G0 X[EXISTS[#1]]\n").find("named parameter") != std::string::npos);
    CHECK(error_of("#1 2\n").find("without '='") != std::string::npos);
    CHECK(error_of("#<_x> = 2\n") == "p.nc:line 1: #<_x> is read-only");
    CHECK(error_of("G0 X[EXP[1000]]\n").find("not finite") != std::string::npos);
    CHECK(error_of("G0 X" + std::string(300, '[') + "1" + std::string(300, ']') + "\n")
              .find("nested too deeply") != std::string::npos);
}

TEST_CASE("a rotary axis that moves is refused with one line; one that stays is accepted")
{
    CHECK(error_of("G21 F100\nG1 X1 A0\nG1 X2 A15\n") ==
          "p.nc:line 3: A15 turns a rotary axis: basso simulates three axes (X Y Z)");
    CHECK(error_of("G21 G91 F100\nG1 X1 B0 C0\nG1 C-2\n").find("line 3: C-2 turns a rotary") !=
          std::string::npos);
    CHECK(interpret("G21 F100\nG0 X1 A0 B0 C0\nM2\n", "p.nc").motions.size() == 1);
}

TEST_CASE("feed modes: G93 and G95 feeds become mm/min")
{
    // G93: F is 1/minutes, so a 10 mm move at F2 takes 30 s: 20 mm/min.
    const Program p = interpret("G21 G93\nG1 X10 F2\nG94 F300\nG1 X0\nS2000 M3\nG95 F0.05\nG1 "
                                "X5\nG20 G95 F0.001\nG1 X0\nM2\n",
                                "p.nc");
    REQUIRE(p.motions.size() == 4);
    CHECK(p.motions[0].feed == Approx(20.0));
    CHECK(p.motions[1].feed == Approx(300.0));
    CHECK(p.motions[2].feed == Approx(100.0));               // 0.05 mm/rev x 2000 rpm
    CHECK(p.motions[3].feed == Approx(0.001 * 25.4 * 2000)); // inch/rev
    CHECK(error_of("G21 G95 F0.1\nG1 X1\n")
              .find("line 2: G1 in feed per revolution mode (G95) "
                    "with spindle speed 0") != std::string::npos);
    CHECK(error_of("G21 G93\nG1 X1 F1\nG1 X2\n")
              .find("line 3: G1 in inverse time mode (G93) "
                    "needs F on its line") != std::string::npos);
    // G94 forgets the feed rate, as LinuxCNC does
    CHECK(error_of("G21 F100\nG1 X1\nG94\nG1 X2\n").find("line 4: G1 with no feed rate") !=
          std::string::npos);
}

TEST_CASE("tool changes: M6 and M61 switch the tool, its table length goes with the motions")
{
    InterpOptions o;
    o.tools = read_tool_table("T1 P1 Z10 D6 ;flat\nT2 P2 Z20.5 D3 ;ball:3\n", "t.tbl");
    const Program p = interpret("G21 F100\nT1 M6\nG43 H1\nG0 X1 Z5\nT2 M6 G43\nG1 Z-1\nM61 "
                                "Q1\nG49\nG1 X3\nM2\n",
                                "p.nc", o);
    REQUIRE(p.motions.size() == 3);
    CHECK(p.motions[0].tool == 1);
    CHECK(p.motions[0].end.z == Approx(15.0)); // the controlled point: Z5 + 10
    CHECK(p.motions[0].tool_length == 10.0);   // the tip is at Z5
    CHECK(p.motions[1].tool == 2);
    CHECK(p.motions[1].end.z == Approx(-1 + 20.5));
    CHECK(p.motions[1].tool_length == 20.5);
    CHECK(p.motions[2].tool == 1);
    CHECK(p.motions[2].tool_length == 10.0);
    CHECK(p.motions[2].end.z == Approx(19.5)); // G49 kept the machine point: Z reads 19.5
    REQUIRE(p.tool_switches.size() == 3);
    CHECK(p.tool_switches[2].line == 7);
    CHECK(p.tool_switches[2].tool == 1);
    CHECK(error_of("G21\nG43 H4\nG0 Z1\n") == "no error"); // no table: measured tools
    CHECK(error_of("G21\nG43 H4\n", o) ==
          "p.nc:line 2: G43 H4: tool 4 is not in the tool table (--tool-table)");
}

// The real controller loads the table's entry into the spindle on M61 as on
// M6, so G41 without D uses its diameter. (The standalone rs274's canon does
// not, and compensates by 0 there: M6 is what interp_rs274_test compares.)
TEST_CASE("G41 after M61 compensates by the diameter of the tool M61 names, as after M6")
{
    InterpOptions o;
    o.tools = read_tool_table("T2 P2 Z0 D4 ;flat\nT3 P3 Z0 D2 ;flat\n", "t.tbl");
    const std::string profile = "G0 X-10 Y-10 Z1\nG41\nG1 X0 Y0\nG1 X20\nG1 Y20\n"
                                "G40 G1 X30 Y30\n";
    const Program m61 = interpret("G21 F300\nM61 Q2\n" + profile + "M2\n", "p.nc", o);
    const Program m6 = interpret("G21 F300\nT2 M6\n" + profile + "M2\n", "p.nc", o);
    REQUIRE(m61.motions.size() == m6.motions.size());
    for (std::size_t i = 0; i < m6.motions.size(); ++i) {
        CHECK(m61.motions[i].end.x == m6.motions[i].end.x);
        CHECK(m61.motions[i].end.y == m6.motions[i].end.y);
    }
    // The left side of the +X line at Y0, by tool 2's radius.
    CHECK(m61.motions[2].end.y == Approx(2.0));
}

TEST_CASE("controller files: a .var parameter file and a .tbl tool table")
{
    const auto params = read_parameter_file("5221\t1.5\n\n5222 -2\n", "o.var");
    REQUIRE(params.size() == 2);
    CHECK(params[1] == std::pair<int, double>(5222, -2.0));
    CHECK_THROWS_WITH(read_parameter_file("5221 x\n", "o.var"),
                      "o.var:line 1: expected a parameter number and its value (\"5221 10.0\")");
    CHECK_THROWS_WITH(read_parameter_file("6000 1\n", "o.var"),
                      Catch::Contains("line 1: parameter number out of range"));
    const auto tools = read_tool_table("T3 P1 X0 Z0.5 D0.125 ;1/8 ball\n", "t.tbl", 25.4);
    REQUIRE(tools.size() == 1);
    CHECK(tools[0].number == 3);
    CHECK(tools[0].diameter_mm == Approx(3.175));
    CHECK(tools[0].length_mm == Approx(12.7));
    CHECK(tools[0].comment == "1/8 ball");
    CHECK_THROWS_WITH(read_tool_table("T1 D3\nT1 D4\n", "t.tbl"),
                      "t.tbl:line 2: tool T1 appears twice (also line 1)");
    CHECK_THROWS_WITH(read_tool_table("P1 D3\n", "t.tbl"), Catch::Contains("without T"));
    CHECK_THROWS_WITH(read_tool_table("T1 K3\n", "t.tbl"), Catch::Contains("unknown word 'K3'"));
    // The offsets apply: G54 from the file, in machine units (an inch machine here).
    InterpOptions o;
    o.parameters = params;
    o.machine_unit_mm = 25.4;
    const Program p = interpret("G21\nG0 X1 Y1\nM2\n", "p.nc", o);
    REQUIRE(p.motions.size() == 1);
    CHECK(p.motions[0].end.x == Approx(1 + 1.5 * 25.4));
    CHECK(p.motions[0].end.y == Approx(1 - 2 * 25.4));
}

TEST_CASE("without the controller's offsets G53 G28 G30 are simulated as a retract")
{
    InterpOptions o;
    o.exact_machine_moves = false;
    const Program p =
        interpret("G21 F100\nG0 Z5\nG1 X10 Z-1\nG28 G91 Z0\nG90 G53 G0 Z-2\nM2\n", "p.nc", o);
    REQUIRE(p.motions.size() == 3);
    CHECK(p.motions[2].end.z == 5.0);
    CHECK(p.machine_moves == std::vector<int>{4, 5});
    CHECK(error_of("G21\nG10 L1 P1 Z3\n") ==
          "p.nc:line 2: G10 L1 P1: tool 1 is not in the tool table (--tool-table)");
    CHECK(error_of("G21 F100\nG41 D1\n") == "p.nc:line 2: G41 with tool radius 0: no tool table "
                                            "(--tool-table) gives the tool's diameter");
    InterpOptions one_cutter; // simulate --tool flat:4 without a table
    one_cutter.comp_diameter_mm = 4.0;
    const Program comp = interpret("G21 F100\nG0 X-5 Y-5\nG42 D1\nG1 X0 Y0\nG1 X10\nG40 G1 X15 "
                                   "Y-5\nM2\n",
                                   "p.nc", one_cutter);
    REQUIRE(comp.motions.size() >= 3);
    CHECK(comp.motions[2].end.y == Approx(-2.0)); // right of +X by the cutter's radius
}

TEST_CASE("a system turned by G10 L2 R turns the moves, arcs and offsets in it")
{
    const Program p = interpret("G21 F100\nG10 L2 P1 X10 R90\nG1 X1 Y0\nG2 X0 Y1 I-1 J0\n"
                                "G91 G1 X1\nG90 G92 X0 Y0\nG1 X1\nM2\n",
                                "p.nc");
    REQUIRE(p.motions.size() == 4);
    const auto near = [](const Vec3& a, double x, double y) {
        return std::abs(a.x - x) < 1e-12 && std::abs(a.y - y) < 1e-12;
    };
    CHECK(near(p.motions[0].end, 10.0, 1.0)); // X1 in a system turned a quarter left
    CHECK(near(p.motions[1].end, 9.0, 0.0));  // the arc about the system's origin
    CHECK(near(p.motions[1].centre, 10.0, 0.0));
    CHECK(p.motions[1].clockwise);           // a turn keeps the sense of rotation
    CHECK(near(p.motions[2].end, 9.0, 1.0)); // G91 X1 is along the system's X
    CHECK(near(p.motions[3].end, 9.0, 2.0)); // G92 offsets are turned too
    CHECK(error_of("G21\nG10 L20 P1 X0 R30\n") == "p.nc:line 2: R not allowed in G10 L20");
    CHECK(error_of("G21 F100\nG10 L2 P1 R30\nG18 G2 X1 Z0 I0.5\n")
              .find("G2 in G18/G19 in a rotated coordinate system") != std::string::npos);
}

// Found by the fuzzer: a number past INT_MAX where a whole number is read
// must be refused before it is converted (UBSan flags the conversion).
TEST_CASE("huge numbers where a tool, system or pocket number goes are errors")
{
    const std::string huge = "33333333333333333333333333333333";
    CHECK(error_of("G21\nG10 L2 P" + huge + " X1\n")
              .find("G10 P must be a whole number from 0 to 9") != std::string::npos);
    CHECK(error_of("G21\nG10 L1 P" + huge + " Z1\n").find("P must be a tool number") !=
          std::string::npos);
    CHECK(error_of("G21 F100\nG41 D" + huge + "\n").find("D must be a whole number") !=
          std::string::npos);
    CHECK(error_of("G21\nG43 H" + huge + "\n").find("H must be a whole number") !=
          std::string::npos);
    InterpOptions o;
    o.tools = read_tool_table("T1 P1 Z0 D3 ;\n", "t.tbl");
    CHECK(error_of("G21\nG10 L1 P1 Q" + huge + "\n", o).find("invalid tool orientation") !=
          std::string::npos);
    CHECK_THROWS_AS(read_tool_table("T1 P" + huge + " D3\n", "t.tbl"), InputError);
    InterpOptions far_system;
    far_system.parameters = {{5220, 1e30}};
    CHECK(error_of("G21\nG0 X1\n", far_system) == "no error"); // G54, as for any bad #5220
}

TEST_CASE("canned cycles basso does not run are refused naming them")
{
    CHECK(error_of("G21 F100 M3 S1000\nG0 Z5\nG18 G84 X1 Y-2 Z1 R1\n")
              .find("G84 outside the XY plane (G17) is not simulated") != std::string::npos);
    CHECK(error_of("G21 F100 M4 S1000\nG0 Z5\nG84 X1 Z-2 R1\n") ==
          "p.nc:line 3: G84 with the spindle turning counterclockwise (M4): right-hand tapping "
          "needs M3");
    CHECK(error_of("G21 F100 M3 S1000\nG0 Z5\nG88 X1 Z-2 R1\n") ==
          "p.nc:line 3: G88 needs P (the dwell, seconds)");
    CHECK(error_of("G21 F100\nG0 Z5\nG83 X1 Z-1000 R1 Q0.0001\n")
              .find("more than a million "
                    "pecks") != std::string::npos);
    CHECK(error_of("G21 G93 F1\nG0 Z5\nG81 X1 Z-1 R1\n").find("inverse time") != std::string::npos);
    // G91: R from the initial level, Z from R; L repeats step along X.
    const Program p = interpret("G21 F100\nG0 Z5\nG91 G81 X2 Z-3 R-4 L3\nM2\n", "p.nc");
    double lowest = 0.0;
    int feeds = 0;
    for (const Motion& m : p.motions) {
        lowest = std::min(lowest, m.end.z);
        feeds += m.kind == MotionKind::feed;
    }
    CHECK(feeds == 3);
    CHECK(lowest == Approx(-2.0)); // 5 - 4 - 3
    CHECK(p.motions.back().end.x == Approx(6.0));
}
