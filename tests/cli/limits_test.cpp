// Requests beyond the machine: work whose memory estimate exceeds what the
// process may use, or a program larger than allowed, is refused before it
// is written, with exit 2, one line naming the setting that made it big and
// what would fit, and no output file.
#include "common.hpp"
#include "test_support.hpp"

#include "basso/core/resources.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

using namespace basso;
using test::quoted;
using test::run_basso;
namespace fs = std::filesystem;

namespace {

const fs::path examples = fs::path(BASSO_SOURCE_DIR) / "examples";

void expect_refused(const test::TempDir& dir, const std::string& args,
                    const std::vector<std::string>& words, const std::string& listing = "")
{
    const auto run = run_basso("-q " + args);
    INFO(args << "\nstderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    for (const std::string& w : words)
        CHECK(run.err.find(w) != std::string::npos);
    CHECK(dir.listing() == listing);
}

} // namespace

TEST_CASE("a relief too big for the memory is refused before it is made")
{
    test::TempDir dir;
    const std::string mesh = quoted(examples / "models" / "medallion.stl");
    // 29000 px wide (under the 30000 limit): ~740 M cells, ~47 GB.
    expect_refused(dir, "relief " + mesh + " --width-px 29000 -o " + quoted(dir / "r.exr"),
                   {"--width-px: 29000 px wide", "needs about", "at most", "px wide fits"});
    expect_refused(
        dir, "relief " + mesh + " --width-px 2000 --max-memory 0.05 -o " + quoted(dir / "r.exr"),
        {"--width-px", "the limit set is 50 MB"});
    expect_refused(dir,
                   "relief " + mesh + " --pixel 0.01 --max-memory 0.1 -o " + quoted(dir / "r.exr"),
                   {"--pixel: a grid of 0.01 mm cells", "mm or larger fit"});
    expect_refused(dir, "relief " + mesh + " --pixel 0.0001 -o " + quoted(dir / "r.exr"),
                   {"--pixel: grid of 771613x676575 cells is larger than basso accepts"});
    // What the message says fits does fit.
    const auto run = run_basso("-q relief " + mesh + " --width-px 200 --max-memory 0.5 -o " +
                               quoted(dir / "r.exr"));
    INFO(run.err);
    CHECK(run.exit_code == 0);
}

TEST_CASE("a simulation too big for the memory is refused before it starts")
{
    test::TempDir dir;
    test::write_file(dir / "g.nc", "G21 G90\nG0 Z1\nG0 X1 Y1\nG1 Z-1 F500\nG1 X10\nM30\n");
    expect_refused(dir,
                   "simulate " + quoted(dir / "g.nc") +
                       " --tool ball:3 --stock 84x75x8 --pixel 0.004 --max-memory 2 -o " +
                       quoted(dir / "c.exr"),
                   {"--pixel: a stock of 0.004 mm cells (21000 x 18750)", "the limit set is 2.0 GB",
                    "cells of 0.007", "mm or larger fit"}, // 0.0071 (0.0072 under ASan)
                   "g.nc\n");
}

TEST_CASE("a job too big for its max_memory_gb is refused naming the job and the key")
{
    test::TempDir dir;
    const fs::path job = test::example_job(
        dir, "plaque.toml", {{"tolerance_mm", "max_memory_gb = 0.03\ntolerance_mm"}});
    expect_refused(dir, "run " + quoted(job) + " -o " + quoted(dir / "out"),
                   {job.string(), "key 'input.width_px'", "at most"}, "plaque.toml\n");
}

TEST_CASE("a job whose simulation or machine grid cannot fit stops before its relief")
{
    test::TempDir dir;
    // 0.01 mm simulation cells: 8400 x 7500 cells, about 1 GB.
    fs::path job =
        test::example_job(dir, "plaque.toml",
                          {{"tolerance_mm", "max_memory_gb = 0.5\ntolerance_mm"},
                           {"[boundary]", "[output]\nsim_pixel_mm = 0.01\n\n[boundary]"}});
    expect_refused(dir, "run " + quoted(job) + " -o " + quoted(dir / "out"),
                   {job.string(), "key 'output.sim_pixel_mm': simulating on 8400 x 7500 cells",
                    "the limit set is 500 MB", "mm or larger fit"},
                   "plaque.toml\n");
    job =
        test::example_job(dir, "plaque.toml", {{"tolerance_mm", "grid_mm = 0.001\ntolerance_mm"}});
    expect_refused(dir, "run " + quoted(job) + " -o " + quoted(dir / "out"),
                   {job.string(), "key 'grid_mm': a machine grid of 0.001 mm cells", "fit"},
                   "plaque.toml\n");
}

TEST_CASE("machinable and mill refuse a grid that cannot fit before they make it")
{
    test::TempDir dir;
    const std::string relief = quoted(examples / "models" / "rosette.png");
    expect_refused(dir,
                   "machinable " + relief + " --size-mm 30 --tool ball:1 --resample 0.0005 -o " +
                       quoted(dir / "m.exr"),
                   {"--resample: opening a grid of 0.0005 mm cells (60000 x", "mm or larger fit"});
    expect_refused(dir,
                   "machinable " + relief + " --size-mm 30 --tool ball:1 --max-memory 0.01 -o " +
                       quoted(dir / "m.exr"),
                   {"rosette.png: opening a grid of", "the limit set is 10 MB"});
    expect_refused(dir,
                   "mill " + relief +
                       " --size-mm 30 --depth 1 --post linuxcnc --tool ball:1 --grid 0.0005 -o " +
                       quoted(dir / "out.ngc"),
                   {"--grid: a machine grid of 0.0005 mm cells (60000 x", "mm or larger fit"});
}

TEST_CASE("a program larger than --max-gcode-mb / max_gcode_mb is not written")
{
    test::TempDir dir;
    const fs::path job = test::example_job(dir, "plaque.toml",
                                           {{"tolerance_mm", "max_gcode_mb = 0.05\ntolerance_mm"}});
    expect_refused(
        dir, "run " + quoted(job) + " -o " + quoted(dir / "out"),
        {job.string(), "key 'max_gcode_mb'", "the program would be", "tolerance_mm 0.01"},
        "plaque.toml\n");
    const std::string relief = quoted(examples / "models" / "rosette.png");
    fs::remove(job);
    expect_refused(dir,
                   "mill " + relief +
                       " --size-mm 30 --depth 1 --post linuxcnc --tool ball:1 --stepover 0.2 "
                       "--max-gcode-mb 0.01 -o " +
                       quoted(dir / "out.ngc"),
                   {"--max-gcode-mb: the program would be", "more than the 10 kB allowed",
                    "--tolerance 0.01 mm, --stepover 0.2"});
}

TEST_CASE("a stepover finer than the post writes is refused before any work")
{
    // 1e-6 mm would be one raster line per 0.000001 mm: 30 M lines for a
    // 30 mm relief, written at the same 0.001 mm coordinates.
    test::TempDir dir;
    const std::string relief = quoted(examples / "models" / "rosette.png");
    expect_refused(
        dir,
        "mill " + relief +
            " --size-mm 30 --depth 1 --post linuxcnc --tool ball:1 --stepover 0.000001 "
            "-o " +
            quoted(dir / "out.ngc"),
        {"--stepover: 1e-06 mm is finer than post 'linuxcnc' can write", "use at least 0.001"});
    const fs::path job =
        test::example_job(dir, "plaque.toml", {{"stepover = 0.4", "stepover = 1e-5"}});
    expect_refused(dir, "run " + quoted(job) + " -o " + quoted(dir / "out"),
                   {job.string(), "stepover", "finer than post"}, "plaque.toml\n");
}

TEST_CASE("a raster whose points cannot fit is refused before it is planned")
{
    test::TempDir dir;
    const std::string relief = quoted(examples / "models" / "rosette.png");
    // 30000 lines of 480 points: about 730 MB.
    expect_refused(dir,
                   "mill " + relief +
                       " --size-mm 30 --depth 1 --post linuxcnc --tool ball:1 --stepover 0.001 "
                       "--max-memory 0.2 -o " +
                       quoted(dir / "out.ngc"),
                   {"--stepover: planning lines 0.001 mm apart on 480 x", "the limit set is 200 MB",
                    "mm or more fits"});
    const fs::path job = test::example_job(dir, "plaque.toml",
                                           {{"tolerance_mm", "max_memory_gb = 0.3\ntolerance_mm"},
                                            {"stepover = 0.4", "stepover = 0.002"}});
    expect_refused(dir, "run " + quoted(job) + " -o " + quoted(dir / "out"),
                   {job.string(), "key 'operation[2].stepover': planning lines 0.002 mm apart",
                    "mm or more fits"},
                   "plaque.toml\n");
}

TEST_CASE("a stepover below one cell is honoured and the report says the spacing used")
{
    // 100 px across 80 mm: 0.8 mm cells, finishing lines 0.3 mm apart at most.
    test::TempDir dir;
    const fs::path job = test::example_job(dir, "plaque.toml",
                                           {{"width_px = 400", "width_px = 100"},
                                            {"stepover = 0.4", "stepover = 0.3"},
                                            {"stepover = 0.4", "stepover = 0.3"}});
    const auto run = run_basso("-q run " + quoted(job) + " -o " + quoted(dir / "out"));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const std::string report = test::read_file(dir / "out" / "report.json");
    const auto at = report.find("\"line_spacing_mm\":");
    REQUIRE(at != std::string::npos);
    const double spacing = std::stod(report.substr(at + 18));
    CHECK(spacing <= 0.3);
    CHECK(spacing > 0.25); // evenly spread, not one line per cell row
    CHECK(report.find("\"stepover_mm\":0.3") != std::string::npos);
    CHECK(report.find("\"grid_mm\":0.8") != std::string::npos);
}

TEST_CASE("memory figures are written for people")
{
    CHECK(basso::format_bytes(950) == "950 B");
    CHECK(basso::format_bytes(2.04e9) == "2.0 GB");
    CHECK(basso::format_bytes(47.2e9) == "47 GB");
    CHECK(cli::coarser_pixel(0.004, 0.32) == "0.0071"); // 0.004 / sqrt(0.32) = 0.00707
    CHECK(cli::coarser_pixel(0.05, 1.0) == "0.05");
    CHECK(cli::coarser_pixel(0.05, 0.25) == "0.1");
}
