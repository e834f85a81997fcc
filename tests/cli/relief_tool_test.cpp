// `basso relief --tool` (a tool-aware relief) and `--compare-tools` (tool
// advice): outputs, messages, and exit status 2 with one line for bad input.
#include "basso/io/depth_image.hpp"
#include "basso/io/exr.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/tool/cutter.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace basso;
using test::quoted;
using test::run_basso;

namespace {

/// A dome with narrow grooves on a disk (0.125 mm cells, 40 mm across).
HeightField grooved_dome(bool pixel_known)
{
    const int n = 320;
    HeightField field(n, n, 0.125);
    field.set_pixel_known(pixel_known);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = (c + 0.5) / n * 2 - 1, y = (r + 0.5) / n * 2 - 1;
            const double d2 = x * x + y * y;
            field.set_foreground(r, c, d2 < 0.8);
            const double groove = std::pow(std::fabs(std::sin(12 * x + 5 * y)), 0.3);
            field.at(r, c) =
                d2 < 0.8 ? static_cast<float>(30 * std::sqrt(1 - d2) + 2 * groove) : 0.0f;
        }
    return field;
}

} // namespace

TEST_CASE("relief --tool writes a relief its tool can cut")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", grooved_dome(true));
    const auto ordinary = run_basso("-q relief " + quoted(dir / "in.exr") + " -o " +
                                    quoted(dir / "plain.exr") + " --depth 3");
    REQUIRE(ordinary.exit_code == 0);
    const auto result = run_basso("-q relief " + quoted(dir / "in.exr") + " -o " +
                                  quoted(dir / "out.exr") + " --depth 3 --tool ball:3.175");
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    CHECK(result.out.find("tool-aware for ball:3.175") != std::string::npos);
    const tool::Cutter ball = tool::Cutter::ball(3.175);
    const auto missed = [&](const HeightField& relief) {
        const HeightField opened = morph::opening(relief, ball);
        long fg = 0, off = 0;
        for (std::size_t k = 0; k < relief.size(); ++k)
            if (relief.mask()[k]) {
                ++fg;
                off += opened.heights()[k] - relief.heights()[k] > 0.01f;
            }
        return double(off) / double(fg);
    };
    const HeightField plain = io::read_depth_image(dir / "plain.exr");
    const HeightField aware = io::read_depth_image(dir / "out.exr");
    CHECK(missed(plain) > 0.05); // the grooves are narrower than the ball
    CHECK(missed(aware) <= 0.01);
    CHECK(aware.foreground_range().max == Approx(3.0).margin(1e-3));
}

TEST_CASE("relief --compare-tools prints each tool's detail and finishing time")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", grooved_dome(true));
    const auto result =
        run_basso("-q relief " + quoted(dir / "in.exr") + " -o " + quoted(dir / "out.exr") +
                  " --depth 3 --compare-tools ball:3.175,taper:0.5:10 --scallop 0.02");
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    CHECK(result.out.find("tools (zigzag finishing, scallop 0.02 mm):") != std::string::npos);
    const auto ball = result.out.find("  ball:3.175 ");
    const auto taper = result.out.find("  taper:0.5:10 ");
    REQUIRE(ball != std::string::npos);
    REQUIRE(taper != std::string::npos);
    CHECK(result.out.find("cut keeps", ball) != std::string::npos);
    CHECK(result.out.find("finishing ", taper) != std::string::npos);
}

TEST_CASE("relief --tool and --compare-tools: bad input is one line and exit 2")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", grooved_dome(false));
    io::write_exr(dir / "sized.exr", grooved_dome(true));
    const std::string out = " -o " + quoted(dir / "out.exr") + " --depth 3";
    const auto fails = [&](const std::string& input, const std::string& args,
                           const std::string& flag) {
        const auto r = run_basso("-q relief " + quoted(dir / input) + out + args);
        INFO(args << ": " << r.err);
        CHECK(r.exit_code == 2);
        CHECK(r.err.find(flag) != std::string::npos);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(!std::filesystem::exists(dir / "out.exr"));
    };
    fails("in.exr", " --tool ball:3.175", "--tool"); // no size: the tool's scale is unknown
    fails("sized.exr", " --tool nosuch", "--tool");
    fails("sized.exr", " --compare-tools ball:3.175,,ball:1", "--compare-tools");
    fails("sized.exr", " --compare-tools flat:3", "--compare-tools"); // no scallop to size by
    fails("sized.exr", " --scallop 0.01", "--scallop");               // without --compare-tools
    fails("sized.exr", " --tool ball:3 --tolerance 0", "--tolerance");
}
