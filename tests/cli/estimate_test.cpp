// The one time estimate from the command line: the G-code header of `basso
// mill` and the job report of `basso run` show what `basso simulate` reports
// for the same program, with the machine limits of the post's [machine]
// table, a job's [machine] table, or simulate's options.
#include "test_support.hpp"

#include "basso/io/exr.hpp"

#include "basso/gcode/writer.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <regex>
#include <string>

using namespace basso;
using test::quoted;
using test::run_basso;
namespace fs = std::filesystem;

namespace {

/// A dome, 20 x 20 mm, heights 0..2 mm.
HeightField dome()
{
    HeightField f(40, 40, 0.5, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < 40; ++r)
        for (int c = 0; c < 40; ++c) {
            const double x = (c + 0.5) / 20 - 1, y = (r + 0.5) / 20 - 1;
            f.at(r, c) = static_cast<float>(2.0 * std::max(0.0, 1 - x * x - y * y));
        }
    return f;
}

/// The first `"key":value` (or `"key": value`) after `after` in a JSON text.
double json_number_after(const std::string& json, const std::string& after, const std::string& key)
{
    const auto from = json.find("\"" + after + "\"");
    REQUIRE(from != std::string::npos);
    const std::regex pattern("\"" + key + "\": ?(-?[0-9.eE+-]+)");
    std::smatch match;
    const std::string rest = json.substr(from);
    REQUIRE(std::regex_search(rest, match, pattern));
    return std::stod(match[1]);
}

std::string header_time(const std::string& program)
{
    const std::regex pattern("estimated time: ([^)\\n]*)\\)");
    std::smatch match;
    REQUIRE(std::regex_search(program, match, pattern));
    return match[1];
}

/// Mills the dome with `post`, simulates the program with `sim_args`; returns
/// the header's time and the simulation report's accelerated time.
std::pair<std::string, double> mill_and_simulate(const test::TempDir& dir, const std::string& post,
                                                 const std::string& sim_args)
{
    const auto mill =
        run_basso("-q mill " + quoted(dir / "in.exr") + " -o " + quoted(dir / "out.ngc") +
                  " --post " + post + " --tool ball:2 --stepover 25% --depth 2");
    INFO(mill.err);
    REQUIRE(mill.exit_code == 0);
    const auto sim =
        run_basso("-q simulate " + quoted(dir / "out.ngc") +
                  " --tool ball:2 --stock 20x20x5 --pixel 0.25 -o " + quoted(dir / "cut.exr") +
                  " --report " + quoted(dir / "r.json") + sim_args);
    INFO(sim.err);
    REQUIRE(sim.exit_code == 0);
    const std::string report = test::read_file(dir / "r.json");
    return {header_time(test::read_file(dir / "out.ngc")),
            json_number_after(report, "time", "accelerated_s")};
}

} // namespace

TEST_CASE("mill's G-code header gives the simulation's time, with the post's [machine]")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", dome());
    const auto [header, simulated] = mill_and_simulate(dir, "linuxcnc", "");
    CHECK(simulated > 10);
    CHECK(header == gcode::format_duration(simulated));
    // A slow machine in the post: a longer estimate, still the simulation's.
    test::write_file(dir / "slow.toml",
                     "inherits = \"linuxcnc\"\nname = \"slow\"\n[machine]\nrapid_mm_min = 1000\n"
                     "acceleration_mm_s2 = 20\njunction_deviation_mm = 0.002\n");
    const auto [slow_header, slow] = mill_and_simulate(
        dir, quoted(dir / "slow.toml"), " --rapid 1000 --accel 20 --junction-deviation 0.002");
    CHECK(slow > simulated * 1.2);
    CHECK(slow_header == gcode::format_duration(slow));
}

TEST_CASE("run's report: each operation's estimate is its simulated time, [machine] in the job")
{
    test::TempDir dir;
    const std::string job =
        "post = \"grbl\"\n[input]\nimage = \"" +
        (fs::path(BASSO_SOURCE_DIR) / "examples" / "models" / "rosette.png").string() +
        "\"\nwidth_px = 40\n[relief]\nwidth_mm = 20\ndepth_mm = 1\n"
        "[machine]\nacceleration_mm_s2 = 50\n"
        "[[operation]]\ntype = \"finishing\"\ntool = \"ball:3\"\n"
        "stepover = 1.5\n";
    test::write_file(dir / "job.toml", job);
    const auto run = run_basso("-q run " + quoted(dir / "job.toml") + " -o " + quoted(dir / "out"));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const std::string report = test::read_file(dir / "out" / "report.json");
    const double estimated = json_number_after(report, "operations", "estimated_s");
    const double simulated = json_number_after(report, "simulated", "accelerated_s");
    CHECK(estimated > 0);
    CHECK(estimated == simulated);
    CHECK(header_time(test::read_file(dir / "out" / "job.nc")) ==
          gcode::format_duration(estimated));
    // Faster acceleration, shorter job: the job's key reached the estimate.
    std::string fast = job;
    fast.replace(fast.find("= 50"), 4, "= 5000");
    test::write_file(dir / "fast.toml", fast);
    const auto run2 =
        run_basso("-q run " + quoted(dir / "fast.toml") + " -o " + quoted(dir / "out2"));
    REQUIRE(run2.exit_code == 0);
    const std::string report2 = test::read_file(dir / "out2" / "report.json");
    CHECK(json_number_after(report2, "operations", "estimated_s") < estimated);
    // An unknown machine key is an error naming it.
    std::string bad = job;
    bad.replace(bad.find("acceleration_mm_s2"), 18, "accel");
    test::write_file(dir / "bad.toml", bad);
    const auto run3 =
        run_basso("-q run " + quoted(dir / "bad.toml") + " -o " + quoted(dir / "out3"));
    CHECK(run3.exit_code == 2);
    CHECK(run3.err.find("'machine.accel'") != std::string::npos);
}
