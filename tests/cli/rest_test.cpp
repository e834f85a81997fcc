// Rest finishing from the command line: `basso mill --rest-from` and a job
// operation with rest = true (on the stock the earlier operations left);
// bad values exit 2 with one line naming the flag or key.
#include "test_support.hpp"

#include "basso/io/exr.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <regex>

using namespace basso;
using test::quoted;
using test::run_basso;
namespace fs = std::filesystem;

namespace {

/// A dome with fine ripples a large ball cannot follow, heights >= 0 mm.
HeightField rippled(int n, double pixel)
{
    HeightField f(n, n, pixel, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = (c + 0.5) / n * 2 - 1, y = (r + 0.5) / n * 2 - 1;
            const double d2 = x * x + y * y;
            const double ripple = (x > 0 ? 0.4 : 0.0) * std::sin(40 * x) * std::cos(30 * y);
            f.at(r, c) = d2 < 0.8 ? static_cast<float>(1.0 + std::sqrt(1 - d2) + ripple) : 0.0f;
        }
    return f;
}

/// "cut 1.234 m" of a mill summary, in m.
double cut_m(const std::string& out)
{
    std::smatch m;
    REQUIRE(std::regex_search(out, m, std::regex("cut ([0-9.]+) m")));
    return std::stod(m[1]);
}

std::string job_text(const fs::path& relief, const std::string& third)
{
    return "post = \"linuxcnc\"\n[input]\nimage = \"" + relief.string() +
           "\"\n[relief]\nmethod = \"linear\"\nwidth_mm = 12\ndepth_mm = 1.5\n"
           "[[operation]]\ntype = \"finishing\"\ntool = \"ball:2\"\nstepover = 0.3\n"
           "[[operation]]\ntype = \"finishing\"\ntool = \"ball:0.6\"\nstepover = 0.1\n" +
           third;
}

void expect_broken_job(const std::string& text, const std::string& key)
{
    test::TempDir dir;
    const fs::path job = dir / "job.toml";
    test::write_file(job, text);
    const auto run = run_basso("run " + quoted(job) + " -o " + quoted(dir / "out"));
    INFO(run.err);
    CHECK(run.exit_code == 2);
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    CHECK(run.err.find("'" + key + "'") != std::string::npos);
    CHECK(!fs::exists(dir / "out"));
}

} // namespace

TEST_CASE("mill --rest-from cuts only the rest region")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", rippled(80, 0.15));
    const std::string base = "-q mill " + quoted(dir / "in.exr") +
                             " --post linuxcnc --tool ball:0.6 "
                             "--stepover 0.1 -o ";
    const auto full = run_basso(base + quoted(dir / "full.ngc"));
    INFO(full.err);
    REQUIRE(full.exit_code == 0);
    const auto rest = run_basso(base + quoted(dir / "rest.ngc") + " --rest-from ball:3,ball:2");
    INFO(rest.err);
    REQUIRE(rest.exit_code == 0);
    CHECK(rest.out.find("rest region") != std::string::npos);
    CHECK(cut_m(rest.out) > 0);
    CHECK(cut_m(rest.out) < 0.8 * cut_m(full.out));

    for (const auto& [args, word] : std::vector<std::pair<std::string, std::string>>{
             {"--rest-from ball:x", "--rest-from"},
             {"--rest-from ball:2,", "--rest-from"},
             {"--rest-from ball:2 --rest-min -1", "--rest-min"},
             {"--rest-margin 0.2", "--rest-margin"},
             {"--rest-from ball:2 --rough-tool flat:2", "--rest-from"}}) {
        const auto bad = run_basso(base + quoted(dir / "bad.ngc") + " " + args);
        INFO(args << "\nstderr: " << bad.err);
        CHECK(bad.exit_code == 2);
        CHECK(bad.err.find(word) != std::string::npos);
        CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
        CHECK(!fs::exists(dir / "bad.ngc"));
    }
}

TEST_CASE("mill --pattern pencil: passes along the creases, then the rest zigzag")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", rippled(80, 0.15));
    const std::string base =
        "mill " + quoted(dir / "in.exr") +
        " --post linuxcnc --tool taper:0.5:10 --stepover 0.1 --pattern pencil -o ";
    const auto pencil = run_basso(base + quoted(dir / "pencil.ngc") + " --rest-from ball:3");
    INFO(pencil.err);
    REQUIRE(pencil.exit_code == 0);
    CHECK(pencil.out.find("pencil") != std::string::npos);
    CHECK(cut_m(pencil.out) > 0);
    const auto bad = run_basso(base + quoted(dir / "bad.ngc"));
    INFO(bad.err);
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("--pattern") != std::string::npos);
    CHECK(!fs::exists(dir / "bad.ngc"));
}

TEST_CASE("a job operation with rest = true finishes what the earlier ones left")
{
    test::TempDir dir;
    io::write_exr(dir / "relief.exr", rippled(60, 0.2));
    const std::string full = job_text(dir / "relief.exr", "");
    // The same as a rest operation after the 2 mm ball alone.
    std::string rest = full;
    rest.replace(rest.rfind("stepover = 0.1\n"), 15, "stepover = 0.1\nrest = true\n");
    test::write_file(dir / "full.toml", full);
    test::write_file(dir / "rest.toml", rest);
    const auto a = run_basso("-q run " + quoted(dir / "full.toml") + " -o " + quoted(dir / "a"));
    const auto b = run_basso("run " + quoted(dir / "rest.toml") + " -o " + quoted(dir / "b"));
    INFO(a.err << b.err);
    REQUIRE(a.exit_code == 0);
    REQUIRE(b.exit_code == 0);
    const std::string ja = test::read_file(dir / "a" / "report.json");
    const std::string jb = test::read_file(dir / "b" / "report.json");
    CHECK(jb.find("\"rest_cells\"") != std::string::npos);
    // The rest operation's cut and time inside its region, at most its whole cut and time.
    std::smatch m;
    REQUIRE(std::regex_search(
        jb, m,
        std::regex("\"cut_length_mm\":([0-9.e+-]+),\"rapid_length_mm\":[0-9.e+-]+,"
                   "\"estimated_s\":([0-9.e+-]+),\"rest\":true,\"rest_cells\":[0-9]+,"
                   "\"rest_region\":\\{\"cells\":[0-9]+,\"cut_mm\":([0-9.e+-]+),"
                   "\"feed_s\":([0-9.e+-]+),\"estimated_s\":([0-9.e+-]+)\\}")));
    const double cut = std::stod(m[1]), seconds = std::stod(m[2]);
    const double inside = std::stod(m[3]), inside_s = std::stod(m[5]);
    CHECK(inside > 0);
    CHECK(inside <= cut + 1e-6);
    CHECK(std::stod(m[4]) > 0);
    CHECK(inside_s > 0);
    CHECK(inside_s <= seconds + 1e-6);
    CHECK(ja.find("rest_region") == std::string::npos);
    CHECK(b.out.find("rest region") != std::string::npos);
    // The rest program is shorter than the full second pass.
    CHECK(fs::file_size(dir / "b" / "rest.ngc") < fs::file_size(dir / "a" / "full.ngc"));
}

TEST_CASE("rest keys: bad values exit 2 naming the key")
{
    test::TempDir dir;
    io::write_exr(dir / "relief.exr", rippled(30, 0.4));
    const std::string job = job_text(dir / "relief.exr", "");
    const std::string first = "tool = \"ball:2\"\nstepover = 0.3\n";
    auto with = [&](const std::string& after_first, const std::string& after_second) {
        std::string text = job;
        text.replace(text.find(first), first.size(), first + after_first);
        text.replace(text.rfind("stepover = 0.1\n"), 15, "stepover = 0.1\n" + after_second);
        return text;
    };
    expect_broken_job(with("rest = true\n", ""), "operation[1].rest");
    expect_broken_job(with("", "rest = true\nrest_min_mm = -1\n"), "operation[2].rest_min_mm");
    expect_broken_job(with("", "rest_margin_mm = 0.2\n"), "operation[2].rest_margin_mm");
    expect_broken_job(with("", "rest = 3\n"), "operation[2].rest");
    expect_broken_job(with("", "strategy = \"pencil\"\n"), "operation[2].strategy");
    const std::string rough =
        "[[operation]]\ntype = \"roughing\"\ntool = \"flat:2\"\n[[operation]]\n"
        "type = \"finishing\"\ntool = \"ball:0.6\"\nrest = true\n";
    expect_broken_job(job + rough, "operation[4].rest");
}
