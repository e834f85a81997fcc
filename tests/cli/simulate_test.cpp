// basso simulate from the command line: exit codes, messages, outputs.
#include "basso/io/exr.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace basso;
using basso::test::quoted;
using basso::test::run_basso;

namespace {

const char* groove = "G21 G90\nG0 Z5\nS10000 M3\nG0 X2 Y5\nG1 Z-1 F300\nG1 X18\nG0 Z5\nM30\n";

} // namespace

TEST_CASE("simulate writes the cut, a preview and a report")
{
    test::TempDir dir;
    test::write_file(dir / "groove.nc", groove);
    const auto r = run_basso("simulate " + quoted(dir / "groove.nc") +
                             " --tool flat:2 --stock 20x10x5 --pixel 0.1 -o " +
                             quoted(dir / "cut.exr") + " --png " + quoted(dir / "cut.png") +
                             " --report " + quoted(dir / "r.json") + " --accel 200 -q");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const HeightField cut = io::read_exr(dir / "cut.exr");
    CHECK(cut.cols() == 200);
    CHECK(cut.rows() == 100);
    CHECK(cut.pixel() == Approx(0.1));
    CHECK(cut.at(50, 100) == Approx(-1));
    const std::string report = test::read_file(dir / "r.json");
    CHECK(report.find("\"accelerated_s\"") != std::string::npos);
    CHECK(report.find("\"acceleration_mm_s2\": 200") != std::string::npos);
    CHECK(report.find("\"material_removed_mm3\"") != std::string::npos);
    CHECK(report.find("\"lowest_z_mm\": -1") != std::string::npos);
    CHECK(dir.listing() == "cut.exr\ncut.png\ngroove.nc\nr.json\n");
}

TEST_CASE("a bad program exits 2 naming the line and the word, and writes nothing")
{
    test::TempDir dir;
    test::write_file(dir / "bad.nc", "G21\nG0 X1\nG38.2 Z-5 F10\n");
    const auto r =
        run_basso("simulate " + quoted(dir / "bad.nc") + " --tool ball:3 --stock 20x10x5 -o " +
                  quoted(dir / "cut.exr") + " --report " + quoted(dir / "r.json"));
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("line 3") != std::string::npos);
    CHECK(r.err.find("G38.2") != std::string::npos);
    CHECK(r.err.find('\n') == r.err.size() - 1); // one line
    CHECK(dir.listing() == "bad.nc\n");
}

TEST_CASE("bad options exit 2 before any work")
{
    test::TempDir dir;
    test::write_file(dir / "g.nc", groove);
    const std::string base = "simulate " + quoted(dir / "g.nc") + " -o " + quoted(dir / "c.exr");
    CHECK(run_basso(base + " --tool ball:3 --stock 20x10").exit_code == 2);
    CHECK(run_basso(base + " --tool ball:-3 --stock 20x10x5").exit_code == 2);
    CHECK(run_basso(base + " --tool ball:3 --stock 20x10x5 --pixel 0").exit_code == 2);
    CHECK(run_basso(base + " --tool ball:3 --stock 20x10x5 --accel 0").exit_code == 2);
    CHECK(run_basso(base + " --tool ball:3 --stock 20x10x5 --depth 2").exit_code == 2);
    CHECK(run_basso("simulate " + quoted(dir / "missing.nc") + " --tool ball:3 --stock 2x2x2 -o " +
                    quoted(dir / "c.exr"))
              .exit_code == 2);
    CHECK(dir.listing() == "g.nc\n");
}

TEST_CASE("warnings: a rapid through the stock is reported with its line")
{
    test::TempDir dir;
    test::write_file(dir / "crash.nc", "G0 Z-1\nG0 X10\nM30\n");
    const auto r =
        run_basso("simulate " + quoted(dir / "crash.nc") + " --tool flat:2 --stock 20x10x5 -o " +
                  quoted(dir / "c.exr") + " --report " + quoted(dir / "r.json"));
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("line 1: rapid move (G0) cuts material") != std::string::npos);
    const std::string report = test::read_file(dir / "r.json");
    CHECK(report.find("\"rapid_cut\": 2") != std::string::npos);
    CHECK(report.find("\"line\": 2") != std::string::npos);
}

TEST_CASE("with a target: gouge and leftover maps, heat map, gouging lines")
{
    test::TempDir dir;
    // Target: a 20 x 10 mm relief, the left half 1 mm higher than the right.
    HeightField relief(50, 100, 0.2, 0.0f);
    relief.set_pixel_known(true);
    for (int r = 0; r < 50; ++r)
        for (int c = 0; c < 50; ++c)
            relief.at(r, c) = 1.0f;
    io::write_exr(dir / "target.exr", relief);
    // Runs outside the stock at Z -1, then line 7 crosses it at Z -0.5:
    // 0.5 mm into the high left half, not deep enough on the right.
    test::write_file(dir / "p.nc", "G0 Z5\nM3 S1000\nG0 X10.5 Y-1\nG1 Z-1 F500\nG1 X21 Y-1\n"
                                   "G1 Z-0.5\nG1 X5 Y5\nG0 Z5\n");
    const auto r =
        run_basso("simulate " + quoted(dir / "p.nc") + " --tool flat:1 --stock 20x10x5 -o " +
                  quoted(dir / "cut.exr") + " --target " + quoted(dir / "target.exr") +
                  " --depth 1 --heatmap " + quoted(dir / "heat.png") + " --gouge-map " +
                  quoted(dir / "gouge.exr") + " --leftover-map " + quoted(dir / "left.exr") +
                  " --report " + quoted(dir / "r.json") + " -q");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const std::string report = test::read_file(dir / "r.json");
    CHECK(report.find("\"deviation\"") != std::string::npos);
    CHECK(report.find("{\"line\": 7, \"depth_mm\": 0.5") != std::string::npos);
    const HeightField gouge = io::read_exr(dir / "gouge.exr");
    CHECK(gouge.rows() == 50);
    CHECK(gouge.foreground_range().max == Approx(0.5));
    const HeightField left = io::read_exr(dir / "left.exr");
    CHECK(left.foreground_range().max == Approx(1.0)); // the right half is barely touched
    CHECK(std::filesystem::exists(dir / "heat.png"));
}

TEST_CASE("foreign programs simulate cleanly")
{
    test::TempDir dir;
    for (const char* fixture :
         {"image_to_gcode_dome.ngc", "fusion_grbl_pocket.nc", "vectric_profile.nc"}) {
        INFO(fixture);
        const auto r =
            run_basso("simulate " + quoted(test::data_path(std::string("programs/") + fixture)) +
                      " --tool ball:2 --stock 30x20x5 --pixel 0.2 -o " + quoted(dir / "c.exr") +
                      " --report " + quoted(dir / "r.json") + " -q");
        CHECK(r.exit_code == 0);
        const std::string report = test::read_file(dir / "r.json");
        CHECK(report.find("\"rapid_cut\": 0, \"below_stock\": 0, \"spindle_off\": 0") !=
              std::string::npos);
    }
}

TEST_CASE("simulate --target measures the detail the cut keeps")
{
    // A dome with fine ripples in a disc, 40 x 30 mm at 0.2 mm.
    test::TempDir dir;
    HeightField relief(150, 200, 0.2, 0.0f);
    relief.set_pixel_known(true);
    for (int r = 0; r < 150; ++r)
        for (int c = 0; c < 200; ++c) {
            const double dx = (c - 100) / 70.0, dy = (r - 75) / 70.0, d2 = dx * dx + dy * dy;
            relief.set_foreground(r, c, d2 < 1.0);
            if (d2 < 1.0)
                relief.at(r, c) = static_cast<float>(2.0 * std::sqrt(1.0 - d2) +
                                                     0.15 * std::sin(0.6 * c) * std::sin(0.5 * r));
        }
    io::write_exr(dir / "target.exr", relief);
    auto fidelity = [&](const std::string& tool, const std::string& stepover) {
        const auto mill =
            run_basso("-q mill " + quoted(dir / "target.exr") + " -o " + quoted(dir / "p.nc") +
                      " --post linuxcnc --tool " + tool + " --depth 2 --stepover " + stepover);
        INFO(mill.err);
        REQUIRE(mill.exit_code == 0);
        const auto sim = run_basso("simulate " + quoted(dir / "p.nc") + " --tool " + tool +
                                   " --stock 40x30x4 -o " + quoted(dir / "cut.exr") + " --target " +
                                   quoted(dir / "target.exr") + " --depth 2" + " --report " +
                                   quoted(dir / "r.json"));
        INFO(sim.err);
        REQUIRE(sim.exit_code == 0);
        CHECK(sim.out.find("detail: the cut's shade gain is ") != std::string::npos);
        const std::string report = test::read_file(dir / "r.json");
        const auto at = report.find("\"detail\": {\"shade_gain\": ");
        REQUIRE(at != std::string::npos);
        const auto f = report.find("\"shade_fidelity\": ", at);
        REQUIRE(f != std::string::npos);
        return std::stod(report.substr(f + 18));
    };
    // A 1 mm ball follows the 2 mm ripples; a 6 mm flat end mill cannot.
    const double fine = fidelity("ball:1", "0.2");
    const double coarse = fidelity("flat:6", "2");
    CHECK(fine > 0.6);
    CHECK(coarse < fine - 0.2);
}

TEST_CASE("a roughing and finishing program is simulated with both tools of its tool table")
{
    test::TempDir dir;
    // Centred on X0 Y0, the top at Z0: T1 (6 mm flat) roughs a pocket, T2 (2 mm ball) a groove.
    test::write_file(dir / "job.ngc",
                     "G21 G90 G17 G94\nT1 M6\nG43 H1\nS12000 M3\nG0 X-10 Y-5 Z5\nG1 Z-2 "
                     "F300\nG1 X10\nG1 Y5\nG1 X-10\nG1 Y-5\nG0 Z5\nT2 M6\nG43 H2\nG0 X-10 Y0\nG1 "
                     "Z-3 F200\nG1 X10\nG0 Z5\nM5\nM30\n");
    test::write_file(dir / "tools.tbl",
                     "T1 P1 Z40 D6 ;flat 6 mm roughing\nT2 P2 Z31.5 D2 ;ball:2 finishing\n");
    const auto r = run_basso("simulate " + quoted(dir / "job.ngc") + " --tool-table " +
                             quoted(dir / "tools.tbl") + " --stock auto --pixel 0.1 -o " +
                             quoted(dir / "cut.exr") + " --report " + quoted(dir / "r.json"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    // The stock: X -13 .. 13, Y -8 .. 8 (the moves plus the 3 mm radius), top Z -2 (the highest
    // cut), 1 mm below the lowest (Z -3).
    CHECK(r.out.find("stock 26 x 16 x 2 mm, its lower-left top corner at X-13 Y-8 Z-2") !=
          std::string::npos);
    CHECK(r.out.find("T1 flat:6:") != std::string::npos);
    CHECK(r.out.find("T2 ball:2:") != std::string::npos);
    CHECK(r.err.find("tool_change") == std::string::npos);
    const HeightField cut = io::read_exr(dir / "cut.exr");
    CHECK(cut.cols() == 260);
    CHECK(cut.rows() == 160);
    // The groove's bottom at X0 Y0 is 1 mm below the stock's top; the pocket's
    // rim (the 6 mm tool went round it at Z -2, the top) is uncut.
    CHECK(cut.at(80, 130) == Approx(-1.0).margin(2e-3));
    CHECK(cut.at(80, 160) == Approx(-1.0).margin(2e-3));
    const std::string report = test::read_file(dir / "r.json");
    CHECK(report.find("\"tools\": [") != std::string::npos);
    CHECK(report.find("\"origin_mm\": [-13, -8, -2]") != std::string::npos);
}

TEST_CASE("a tool with no shape is an error naming the line that loads it")
{
    test::TempDir dir;
    test::write_file(dir / "job.ngc", "G21\nT1 M6\nG0 X1 Z1\nG1 Z-1 F100\nT7 M6\nG1 X5\nM2\n");
    test::write_file(dir / "tools.tbl", "T1 P1 Z0 D3\nT7 P7 Z0 ;no diameter\n");
    const std::string base = "simulate " + quoted(dir / "job.ngc") + " --tool-table " +
                             quoted(dir / "tools.tbl") + " --stock 20x10x5 -o " +
                             quoted(dir / "cut.exr");
    const auto r = run_basso(base);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("job.ngc:line 5: tool T7 has no shape") != std::string::npos);
    CHECK(r.err.find('\n') == r.err.size() - 1);
    // --tool gives the tools the table lacks a shape for.
    CHECK(run_basso(base + " --tool ball:1 -q").exit_code == 0);
    // --stock-origin moves the stock under a program centred on X0 Y0.
    const auto placed = run_basso(base + " --tool ball:1 --stock-origin -10 -5 0 --pixel 0.5");
    CHECK(placed.exit_code == 0);
    CHECK(placed.out.find("lower-left top corner at X-10 Y-5 Z0") != std::string::npos);
}

TEST_CASE("basso's tool library with tool numbers is a --tool-table and G41 reads its diameter")
{
    test::TempDir dir;
    test::write_file(dir / "tools.toml", "[[tool]]\nname = \"rough\"\nnumber = 1\nshape = "
                                         "\"flat\"\ndiameter = 6\nlength = 40\n\n[[tool]]\nname "
                                         "= \"fine\"\nnumber = 2\nspec = \"ball:2\"\n\n[[tool]]\n"
                                         "name = \"spare\"\nshape = \"flat\"\ndiameter = 1\n");
    // A 20 x 10 rectangle cut with G41 by the 6 mm tool, then a groove by the ball.
    test::write_file(dir / "job.ngc",
                     "G21 G90 G17 F500\nT1 M6\nG43 H1\nG0 X-5 Y-5 Z5\nG1 Z-1\nG41 D1\nG1 X0 Y0\n"
                     "G1 X20\nG1 Y10\nG1 X0\nG1 Y0\nG40 G1 X-5 Y-5\nG0 Z5\nT2 M6\nG43 H2\n"
                     "G0 X5 Y5\nG1 Z-2\nG1 X15\nG0 Z5\nM30\n");
    const auto r = run_basso("simulate " + quoted(dir / "job.ngc") + " --tool-table " +
                             quoted(dir / "tools.toml") + " --stock auto --pixel 0.1 -o " +
                             quoted(dir / "cut.exr"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("T1 flat:6") != std::string::npos);
    CHECK(r.out.find("T2 ball:2") != std::string::npos);
    // Compensated: G41 on a counter-clockwise path is inside the rectangle, the
    // tool's centre 3 mm in (X3..X17): the stock ends at X20, not X23 + 3.
    CHECK(r.out.find("stock 28 x 18 x 2 mm, its lower-left top corner at X-8 Y-8") !=
          std::string::npos);
    // A library without numbers is no tool table.
    test::write_file(dir / "plain.toml",
                     "[[tool]]\nname = \"a\"\nshape = \"flat\"\ndiameter = 1\n");
    const auto plain =
        run_basso("simulate " + quoted(dir / "job.ngc") + " --tool-table " +
                  quoted(dir / "plain.toml") + " --stock auto -o " + quoted(dir / "cut2.exr"));
    CHECK(plain.exit_code == 2);
    CHECK(plain.err.find("no [[tool]] has a 'number'") != std::string::npos);
}
