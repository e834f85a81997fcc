// Scallop height as the finishing input: `basso mill --scallop MM` and a job
// operation's scallop_mm give the stepover 2 * r(MM) (toolpath/scallop.hpp);
// bad values exit 2 with one line naming the flag or key.
#include "test_support.hpp"

#include "basso/io/exr.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace basso;
using test::run_basso;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p)
{
    return "'" + p.string() + "'";
}

/// A dome, heights >= 0 mm.
HeightField dome(int n, double pixel)
{
    HeightField f(n, n, pixel, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = (c + 0.5) / n * 2 - 1, y = (r + 0.5) / n * 2 - 1;
            const double d2 = x * x + y * y;
            f.at(r, c) = d2 < 0.8 ? static_cast<float>(std::sqrt(1 - d2)) : 0.0f;
        }
    return f;
}

/// "cut 1.234 m" of a mill summary, in m.
double cut_m(const std::string& out)
{
    const auto at = out.find("cut ");
    REQUIRE(at != std::string::npos);
    return std::stod(out.substr(at + 4));
}

std::string read_text(const fs::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string job_text(const fs::path& relief, const std::string& operation)
{
    return "post = \"linuxcnc\"\n[input]\nimage = \"" + relief.string() +
           "\"\n[relief]\nmethod = \"linear\"\nwidth_mm = 8\ndepth_mm = 1\n"
           "[[operation]]\ntype = \"finishing\"\n" +
           operation;
}

} // namespace

TEST_CASE("mill --scallop plans lines 2 * r(h) apart and says so")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", dome(40, 0.2));
    const std::string base = "mill " + q(dir / "in.exr") + " --post linuxcnc --tool ball:2 -o ";
    const auto run = run_basso(base + q(dir / "s.ngc") + " --scallop 0.01");
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    // Ball radius 1: 2 * sqrt(2 * 1 * 0.01 - 0.01^2) = 0.282135 mm.
    CHECK(run.err.find("--scallop 0.01 mm: raster lines 0.282") != std::string::npos);
    CHECK(read_text(dir / "s.ngc").find("scallop 0.01 mm: stepover 0.282") != std::string::npos);
    CHECK(run.out.find("steep cross pass on") != std::string::npos);
    // The dome's flanks get the cross pass: more cut than the plain raster.
    const auto plain = run_basso("-q " + base + q(dir / "t.ngc") + " --stepover 0.2821347195");
    REQUIRE(plain.exit_code == 0);
    CHECK(cut_m(run.out) > cut_m(plain.out));
}

TEST_CASE("mill --scallop: bad values and a flat end mill exit 2 naming --scallop")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", dome(20, 0.2));
    const std::string base =
        "-q mill " + q(dir / "in.exr") + " --post linuxcnc -o " + q(dir / "bad.ngc") + " ";
    for (const std::string args :
         {"--tool flat:2 --scallop 0.01", "--tool ball:2 --scallop 0", "--tool ball:2 --scallop -1",
          "--tool ball:2 --scallop 0.01 --stepover 0.2"}) {
        INFO(args);
        const auto bad = run_basso(base + args);
        INFO(bad.err);
        CHECK(bad.exit_code == 2);
        CHECK(bad.err.find("--scallop") != std::string::npos);
        CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
        CHECK(!fs::exists(dir / "bad.ngc"));
    }
}

TEST_CASE("job scallop_mm gives the stepover, a flat tool or 0 or a stepover too exit 2")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", dome(20, 0.4));
    const fs::path relief = dir / "in.exr";
    test::write_file(dir / "ok.toml", job_text(relief, "tool = \"ball:2\"\nscallop_mm = 0.01\n"));
    const auto ok = run_basso("-q run " + q(dir / "ok.toml") + " -o " + q(dir / "out"));
    INFO(ok.err);
    REQUIRE(ok.exit_code == 0);
    bool found = false;
    for (const auto& e : fs::directory_iterator(dir / "out"))
        if (e.path().extension() == ".ngc")
            found = found || read_text(e.path()).find("scallop 0.01 mm: stepover 0.282") !=
                                 std::string::npos;
    CHECK(found);
    CHECK(read_text(dir / "out" / "report.json").find("\"scallop_mm\":0.01,") != std::string::npos);
    for (const std::string op :
         {"tool = \"flat:2\"\nscallop_mm = 0.01\n", "tool = \"ball:2\"\nscallop_mm = 0\n",
          "tool = \"ball:2\"\nscallop_mm = 0.01\nstepover = 0.2\n"}) {
        INFO(op);
        test::write_file(dir / "bad.toml", job_text(relief, op));
        const auto bad = run_basso("run " + q(dir / "bad.toml") + " -o " + q(dir / "bad"));
        INFO(bad.err);
        CHECK(bad.exit_code == 2);
        CHECK(bad.err.find("'operation[1].scallop_mm'") != std::string::npos);
        CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
        CHECK(!fs::exists(dir / "bad"));
    }
}
