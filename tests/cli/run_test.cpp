// Command-line runs of `basso run`: every example job (at a reduced
// resolution) runs end to end and its simulated cut does not gouge the relief
// beyond the tolerance; broken job files exit 2 with one line naming the file
// and the key; a failed run leaves nothing behind.
#include "test_support.hpp"

#include "basso/gcode/parser.hpp"
#include "basso/sim/simulate.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <omp.h>

using namespace basso;
using test::quoted;
using test::run_basso;
namespace fs = std::filesystem;

namespace {

const fs::path examples = fs::path(BASSO_SOURCE_DIR) / "examples";

/// A number from report.json: the first `"key":value` after `after`.
double report_number(const std::string& json, const std::string& after, const std::string& key)
{
    const auto from = json.find("\"" + after + "\"");
    REQUIRE(from != std::string::npos);
    const std::regex pattern("\"" + key + "\":(-?[0-9.eE+-]+)");
    std::smatch match;
    const std::string rest = json.substr(from);
    REQUIRE(std::regex_search(rest, match, pattern));
    return std::stod(match[1]);
}

void expect_ran(const test::RunResult& run, const fs::path& out,
                const std::vector<std::string>& files)
{
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    for (const std::string& f : files) {
        INFO(f);
        CHECK(fs::file_size(out / f) > 0);
    }
    // Nothing but the outputs: the staging folder is gone.
    for (const auto& entry : fs::directory_iterator(out))
        CHECK(entry.path().filename().string().rfind(".basso-run", 0) != 0);
}

const std::vector<std::string> common_outputs = {"relief.exr",   "relief.png",  "relief.stl",
                                                 "cut.exr",      "cut.png",     "deviation.png",
                                                 "toolpath.png", "report.json", "report.html"};

} // namespace

TEST_CASE("the plaque example runs and does not gouge")
{
    test::TempDir dir;
    const fs::path job = test::example_job(dir, "plaque.toml",
                                           {{"width_px = 400", "width_px = 200"},
                                            {"stepover = 0.4", "stepover = 0.8"},
                                            {"stepover = 0.4", "stepover = 0.8"}});
    const auto run = run_basso("-q run " + quoted(job) + " -o " + quoted(dir / "out"));
    auto files = common_outputs;
    files.push_back("plaque.ngc");
    expect_ran(run, dir / "out", files);
    const std::string report = test::read_file(dir / "out" / "report.json");
    CHECK(report_number(report, "deviation", "max_gouge_mm") <= 0.01);
    // Three operations, each with its time estimate and path length.
    CHECK(report.find("\"finishing ball-3.175 at 90 deg\"") != std::string::npos);
    CHECK(report_number(report, "operations", "cut_length_mm") > 0);
    CHECK(run.out.find("roughing flat-3.175") != std::string::npos);
    CHECK(run.out.find("deviation: max gouge") != std::string::npos);
    // The gradient relief shows more fine detail than a linear one; the cut
    // keeps some of it.
    CHECK(report_number(report, "detail", "shade_gain") > 1.5);
    CHECK(report_number(report, "detail", "shade_fidelity") > 0.5);
    CHECK(report_number(report, "cut", "shade_fidelity") > 0.3);
    CHECK(report_number(report, "detail", "cut_keeps") > 0.5);
    CHECK(run.out.find("detail: relief shade gain") != std::string::npos);
}

TEST_CASE("the coin die example runs and does not gouge")
{
    test::TempDir dir;
    const fs::path job = test::example_job(dir, "coin_die.toml",
                                           {{"width_px = 340", "width_px = 136"},
                                            {"stepover = 0.2", "stepover = 0.5"},
                                            {"stepover = 0.2", "stepover = 0.5"}});
    const auto run = run_basso("-q run " + quoted(job) + " -o " + quoted(dir / "out"));
    auto files = common_outputs;
    files.push_back("coin_die.tap");
    expect_ran(run, dir / "out", files);
    const std::string report = test::read_file(dir / "out" / "report.json");
    CHECK(report_number(report, "deviation", "max_gouge_mm") <= 0.01);
    CHECK(report.find("\"die\":true") != std::string::npos);
}

TEST_CASE("the depth-image example runs, one file per tool for GRBL")
{
    test::TempDir dir;
    const fs::path job = test::example_job(
        dir, "rosette.toml",
        {{"width_px = 300", "width_px = 100"}, {"stepover = 0.4", "stepover = 1.2"}});
    const auto run = run_basso("-q run " + quoted(job) + " -o " + quoted(dir / "out"));
    auto files = common_outputs;
    files.push_back("rosette_T1.nc");
    files.push_back("rosette_T2.nc");
    expect_ran(run, dir / "out", files);
    const std::string report = test::read_file(dir / "out" / "report.json");
    CHECK(report_number(report, "deviation", "max_gouge_mm") <= 0.01);
    // Each operation cuts at its own feed: the job's for finishing, the tool
    // library's for roughing.
    CHECK(test::read_file(dir / "out" / "rosette_T2.nc").find("F1500") != std::string::npos);
    CHECK(test::read_file(dir / "out" / "rosette_T1.nc").find("F1200") != std::string::npos);
    CHECK(test::read_file(dir / "out" / "rosette_T1.nc").find("F1500") == std::string::npos);
}

namespace {

/// A small valid job: the rosette image at 40 px, one finishing operation.
std::string small_job()
{
    return "post = \"grbl\"\n"
           "[input]\nimage = \"" +
           (examples / "models" / "rosette.png").string() +
           "\"\nwidth_px = 40\n"
           "[relief]\nwidth_mm = 20\ndepth_mm = 1\n"
           "[[operation]]\ntype = \"finishing\"\ntool = \"ball:3\"\nstepover = 1.5\n";
}

/// Runs a broken variant of the small job: exit 2, one line naming the job
/// file and `key`, no output folder.
void expect_broken(const std::string& job_text, const std::string& key)
{
    test::TempDir dir;
    const fs::path job = dir / "job.toml";
    test::write_file(job, job_text);
    const auto run = run_basso("run " + quoted(job) + " -o " + quoted(dir / "out"));
    INFO(run.err);
    CHECK(run.exit_code == 2);
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    CHECK(run.err.find(job.string()) != std::string::npos);
    CHECK(run.err.find("'" + key + "'") != std::string::npos);
    CHECK(!fs::exists(dir / "out"));
}

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

} // namespace

TEST_CASE("a missing job file exits 2 naming it")
{
    const auto run = run_basso("run /nonexistent/job.toml");
    CHECK(run.exit_code == 2);
    CHECK(run.err.find("/nonexistent/job.toml") != std::string::npos);
}

TEST_CASE("the small job runs")
{
    test::TempDir dir;
    test::write_file(dir / "job.toml", small_job());
    const auto run = run_basso("-q run " + quoted(dir / "job.toml") + " -o " + quoted(dir / "out"));
    INFO(run.err);
    CHECK(run.exit_code == 0);
    CHECK(fs::exists(dir / "out" / "job.nc"));
}

TEST_CASE("a job's relief is made for its last finishing tool, and compares tools")
{
    test::TempDir dir;
    const std::string job =
        replaced(small_job(), "depth_mm = 1", "depth_mm = 1\ncompare_tools = \"ball:3,ball:1\"");
    test::write_file(dir / "job.toml", job);
    const auto run = run_basso("-q run " + quoted(dir / "job.toml") + " -o " + quoted(dir / "out"));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const std::string report = test::read_file(dir / "out" / "report.json");
    CHECK(report.find("\"tool_aware\":{\"tool\":\"ball:3\"") != std::string::npos);
    CHECK(report_number(report, "tool_advice", "finishing_s") > 0);
    CHECK(report.find("{\"tool\":\"ball:1\",\"cut_shade_gain\"") != std::string::npos);
    CHECK(run.out.find("relief made for ball:3") != std::string::npos);
    CHECK(run.out.find("  tools (zigzag finishing, scallop 0.01 mm):") != std::string::npos);

    test::write_file(dir / "plain.toml",
                     replaced(small_job(), "depth_mm = 1", "depth_mm = 1\ntool_aware = false"));
    const auto plain =
        run_basso("-q run " + quoted(dir / "plain.toml") + " -o " + quoted(dir / "plain"));
    REQUIRE(plain.exit_code == 0);
    CHECK(test::read_file(dir / "plain" / "report.json").find("\"tool_aware\":null") !=
          std::string::npos);
}

TEST_CASE("broken job files exit 2 naming the file and the key")
{
    const std::string job = small_job();
    SECTION("unknown key")
    {
        expect_broken(replaced(job, "depth_mm = 1", "depth_mm = 1\ndepht = 2"), "relief.depht");
    }
    SECTION("unknown key in an operation")
    {
        expect_broken(replaced(job, "stepover = 1.5", "stepover = 1.5\nspeed = 3"),
                      "operation[1].speed");
    }
    SECTION("missing input")
    {
        expect_broken(replaced(job, "rosette.png", "nothing.png"), "input.image");
    }
    SECTION("bad tool")
    {
        expect_broken(replaced(job, "ball:3", "ball-99"), "operation[1].tool");
    }
    SECTION("bad number")
    {
        expect_broken(replaced(job, "depth_mm = 1", "depth_mm = -1"), "relief.depth_mm");
    }
    SECTION("wrong type")
    {
        expect_broken(replaced(job, "width_px = 40", "width_px = \"40\""), "input.width_px");
    }
    SECTION("stepover larger than the tool")
    {
        expect_broken(replaced(job, "stepover = 1.5", "stepover = 4"), "operation[1].stepover");
    }
    SECTION("a tolerance finer than the post writes coordinates")
    {
        expect_broken("tolerance_mm = 1e-9\n" + job, "tolerance_mm");
    }
    SECTION("a surface that is neither points nor triangles")
    {
        expect_broken("surface = \"mesh\"\n" + job, "surface");
    }
    SECTION("a tool-aware die, and tools to compare that cannot be")
    {
        expect_broken("die = true\n" +
                          replaced(job, "depth_mm = 1", "depth_mm = 1\ntool_aware = true"),
                      "relief.tool_aware");
        expect_broken(replaced(job, "depth_mm = 1", "depth_mm = 1\ncompare_tools = \"ball:1,,\""),
                      "relief.compare_tools");
        expect_broken(replaced(job, "depth_mm = 1", "depth_mm = 1\ncompare_tools = \"flat:3\""),
                      "relief.compare_tools");
    }
    SECTION("unknown post")
    {
        expect_broken(replaced(job, "\"grbl\"", "\"nope\""), "post");
    }
    SECTION("roughing with a V-bit, and its stepover")
    {
        const std::string rough = "[[operation]]\ntype = \"roughing\"\ntool = \"vbit:6:60\"\n";
        const std::string first = "[[operation]]\ntype = \"finishing\"";
        expect_broken(replaced(job, first, rough + first), "operation[1].tool");
        const std::string wide =
            "[[operation]]\ntype = \"roughing\"\ntool = \"flat:3\"\nstepover = 4\n";
        expect_broken(replaced(job, first, wide + first), "operation[1].stepover");
    }
}

TEST_CASE("a job that fails on valid input leaves nothing behind")
{
    test::TempDir dir;
    // A circle boundary larger than the stock is refused only when the
    // toolpaths are planned, after the relief is made.
    const std::string job = small_job() + "[boundary]\nshape = \"circle\"\ndiameter_mm = 500\n";
    test::write_file(dir / "job.toml", job);
    const auto run = run_basso("-q run " + quoted(dir / "job.toml") + " -o " + quoted(dir / "out"));
    INFO(run.err);
    CHECK(run.exit_code == 2);
    CHECK(run.err.find("boundary") != std::string::npos);
    CHECK(!fs::exists(dir / "out"));
}

namespace {

/// A seeded random program of `moves` feed moves over a 20 x 20 mm stock.
std::string random_program(std::uint32_t seed, int moves)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> xy(0.0, 20.0), z(-3.0, 0.5);
    std::string text = "G21 G90 G0 Z5\nG0 X0 Y0\nG1 Z0 F500\n";
    for (int k = 0; k < moves; ++k)
        text += "G1 X" + std::to_string(xy(rng)) + " Y" + std::to_string(xy(rng)) + " Z" +
                std::to_string(z(rng)) + "\n";
    return text + "G0 Z5\n";
}

} // namespace

TEST_CASE("operations simulated in order equal one program simulated at once")
{
    // basso run simulates each operation on the stock the previous one left
    // (SimOptions::start): the cut must be exactly the cut of both at once.
    const std::string a = random_program(7, 40), b = random_program(11, 40);
    const tool::Cutter cutter = tool::Cutter::ball(3.0);
    sim::StockSpec stock{20.0, 20.0, 5.0, 0.25};
    const auto first = sim::simulate(gcode::parse_program(a, "a"), cutter, stock);
    sim::SimOptions continued;
    continued.start = &first.cut;
    const auto second = sim::simulate(gcode::parse_program(b, "b"), cutter, stock, continued);
    const auto both = sim::simulate(gcode::parse_program(a + b, "ab"), cutter, stock);
    REQUIRE(second.cut.size() == both.cut.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < both.cut.size(); ++i)
        differ += second.cut.heights()[i] != both.cut.heights()[i] ? 1 : 0;
    CHECK(differ == 0);
    CHECK(first.stats.removed_mm3 + second.stats.removed_mm3 ==
          Approx(both.stats.removed_mm3).epsilon(1e-9));
    CHECK(second.stats.removed_mm3 > 0);
}

namespace {

/// Every F word of a G-code program, in order.
std::vector<double> feed_words(const std::string& program)
{
    std::vector<double> out;
    const std::regex word("F([0-9.]+)");
    for (auto it = std::sregex_iterator(program.begin(), program.end(), word);
         it != std::sregex_iterator(); ++it)
        out.push_back(std::stod((*it)[1]));
    return out;
}

} // namespace

TEST_CASE("basso run cuts at the feeds basso mill cuts at, ramps included")
{
    // Roughing and finishing with flat end mills (both ramp in) at a feed
    // high enough that the ramps are capped by the plunge rate:
    // min(5000, 300 / sin 5 deg) = F3442. The relief is 20 mm at 0.5 mm, the
    // finishing stepover 3 cells, so mill plans on the same grid as run.
    test::TempDir dir;
    const std::string job = small_job() + "feed = 5000\nplunge = 300\ntool = \"flat:2\"\n";
    const std::string rough = "[[operation]]\ntype = \"roughing\"\ntool = \"flat:3\"\n"
                              "stepdown_mm = 0.5\nfeed = 5000\nplunge = 300\n";
    std::string text = replaced(job, "tool = \"ball:3\"\n", "");
    text = replaced(text, "[[operation]]\ntype = \"finishing\"",
                    rough + "[[operation]]\ntype = \"finishing\"");
    text = replaced(text, "\"grbl\"", "\"linuxcnc\"");
    test::write_file(dir / "job.toml", text);
    const auto run = run_basso("-q run " + quoted(dir / "job.toml") + " -o " + quoted(dir / "out"));
    INFO(text << "\n" << run.err);
    REQUIRE(run.exit_code == 0);
    const auto mill = run_basso("-q mill " + quoted(dir / "out" / "relief.exr") + " -o " +
                                quoted(dir / "mill.ngc") +
                                " --post linuxcnc --tool flat:2 --stepover 1.5 --rough-tool "
                                "flat:3 --stepdown 0.5 --feed 5000 --plunge 300");
    INFO(mill.err);
    REQUIRE(mill.exit_code == 0);
    const std::vector<double> from_run = feed_words(test::read_file(dir / "out" / "job.ngc"));
    const std::vector<double> from_mill = feed_words(test::read_file(dir / "mill.ngc"));
    CHECK(std::count(from_mill.begin(), from_mill.end(), 3442.0) > 0);
    CHECK(from_run == from_mill);
}

TEST_CASE("a job's steps take more threads on a busy machine, and say so")
{
    const int cores = std::max(1, omp_get_num_procs());
    test::TempDir dir;
    const fs::path job = test::example_job(dir, "plaque.toml",
                                           {{"width_px = 400", "width_px = 120"},
                                            {"stepover = 0.4", "stepover = 1.0"},
                                            {"stepover = 0.4", "stepover = 1.0"}});
    const auto step_threads = [&](const std::string& env) {
        const auto run = run_basso("-q run " + quoted(job) + " -o " + quoted(dir / "out"), env);
        INFO(run.err);
        REQUIRE(run.exit_code == 0);
        const std::string report = test::read_file(dir / "out" / "report.json");
        std::map<std::string, int> threads;
        const std::regex step(
            R"re(\{"name":"([^"]*)","seconds":[-0-9.eE+]+,"threads":([0-9]+)\})re");
        for (auto it = std::sregex_iterator(report.begin(), report.end(), step);
             it != std::sregex_iterator(); ++it)
            threads[(*it)[1].str()] = std::stoi((*it)[2].str());
        REQUIRE(threads.count("relief") == 1);
        REQUIRE(threads.count("write outputs") == 1);
        return threads;
    };
    for (const auto& [name, n] : step_threads("OMP_NUM_THREADS=1")) {
        INFO(name);
        CHECK(n == 1);
    }
    const test::BusyProcesses busy(2); // each step sees two or more tasks ready to run
    for (const auto& [name, n] : step_threads("env -u OMP_NUM_THREADS")) {
        INFO(name);
        if (name == "write outputs") {
            CHECK(n == cores); // the outputs' memory: on the cores alone
        } else {
            CHECK(n > cores);
            CHECK(n <= 2 * cores);
        }
    }
}
