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
using test::run_basso;
namespace fs = std::filesystem;

namespace {

const fs::path examples = fs::path(BASSO_SOURCE_DIR) / "examples";

std::string q(const fs::path& p)
{
    return "'" + p.string() + "'";
}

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
    const std::string mesh = q(examples / "models" / "medallion.stl");
    // 29000 px wide (under the 30000 limit): ~740 M cells, ~47 GB.
    expect_refused(dir, "relief " + mesh + " --width-px 29000 -o " + q(dir / "r.exr"),
                   {"--width-px: 29000 px wide", "needs about", "at most", "px wide fits"});
    expect_refused(dir,
                   "relief " + mesh + " --width-px 2000 --max-memory 0.05 -o " + q(dir / "r.exr"),
                   {"--width-px", "the limit set is 50 MB"});
    expect_refused(dir, "relief " + mesh + " --pixel 0.01 --max-memory 0.1 -o " + q(dir / "r.exr"),
                   {"--pixel: a grid of 0.01 mm cells", "mm or larger fit"});
    // What the message says fits does fit.
    const auto run =
        run_basso("-q relief " + mesh + " --width-px 200 --max-memory 0.5 -o " + q(dir / "r.exr"));
    INFO(run.err);
    CHECK(run.exit_code == 0);
}

TEST_CASE("a simulation too big for the memory is refused before it starts")
{
    test::TempDir dir;
    test::write_file(dir / "g.nc", "G21 G90\nG0 Z1\nG0 X1 Y1\nG1 Z-1 F500\nG1 X10\nM30\n");
    expect_refused(dir,
                   "simulate " + q(dir / "g.nc") +
                       " --tool ball:3 --stock 84x75x8 --pixel 0.004 --max-memory 2 -o " +
                       q(dir / "c.exr"),
                   {"--pixel: a stock of 0.004 mm cells (21000 x 18750)", "the limit set is 2.0 GB",
                    "cells of 0.007", "mm or larger fit"}, // 0.0071 (0.0072 under ASan)
                   "g.nc\n");
}

TEST_CASE("a job too big for its max_memory_gb is refused naming the job and the key")
{
    test::TempDir dir;
    std::string job = test::read_file(examples / "plaque.toml");
    for (const std::string key : {"tools = \"", "mesh = \""})
        job.insert(job.find(key) + key.size(), examples.string() + "/");
    job.insert(job.find("tolerance_mm"), "max_memory_gb = 0.03\n");
    test::write_file(dir / "job.toml", job);
    expect_refused(dir, "run " + q(dir / "job.toml") + " -o " + q(dir / "out"),
                   {(dir / "job.toml").string(), "key 'input.width_px'", "at most"}, "job.toml\n");
}

TEST_CASE("a program larger than --max-gcode-mb / max_gcode_mb is not written")
{
    test::TempDir dir;
    const std::string job_path = (dir / "job.toml").string();
    std::string job = test::read_file(examples / "plaque.toml");
    for (const std::string key : {"tools = \"", "mesh = \""})
        job.insert(job.find(key) + key.size(), examples.string() + "/");
    test::write_file(dir / "job.toml", "max_gcode_mb = 0.05\n" + job);
    expect_refused(dir, "run " + q(dir / "job.toml") + " -o " + q(dir / "out"),
                   {job_path, "key 'max_gcode_mb'", "the program would be", "tolerance_mm 0.01"},
                   "job.toml\n");
    const std::string relief = q(examples / "models" / "rosette.png");
    fs::remove(dir / "job.toml");
    expect_refused(dir,
                   "mill " + relief +
                       " --size-mm 30 --depth 1 --post linuxcnc --tool ball:1 --stepover 0.2 "
                       "--max-gcode-mb 0.01 -o " +
                       q(dir / "out.ngc"),
                   {"--max-gcode-mb: the program would be", "more than the 10 kB allowed",
                    "--tolerance 0.01 mm, --stepover 0.2"});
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
