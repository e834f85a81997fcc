// Command-line runs of `basso machinable`: exit codes, messages, outputs, and
// no partial output files on failure.
#include "basso/io/depth_image.hpp"
#include "basso/io/exr.hpp"
#include "basso/io/png.hpp"
#include "basso/morph/brute_force.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace basso;
using Catch::Matchers::Contains;
using test::run_basso;

namespace {

/// 40 x 60 cells of 0.25 mm: a plateau 3 mm high with a slot 0.5 mm wide
/// (too narrow for a 2 mm ball) and a gentle dome.
HeightField slotted_field(bool pixel_known = true)
{
    HeightField field(40, 60, 0.25);
    field.set_pixel_known(pixel_known);
    for (int r = 0; r < 40; ++r)
        for (int c = 0; c < 60; ++c) {
            const double x = (c - 30) * 0.25, y = (r - 20) * 0.25;
            float h = static_cast<float>(2.0 + 0.02 * (36.0 - x * x - y * y) / 36.0);
            if (c == 20 || c == 21)
                h = 0.5f;
            field.at(r, c) = h;
        }
    return field;
}

std::string q(const std::filesystem::path& p)
{
    return "'" + p.string() + "'";
}

} // namespace

TEST_CASE("machinable writes the opened relief, the CL surface and the heat map")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", slotted_field());
    const auto result = run_basso("-q machinable " + q(dir / "in.exr") + " --tool ball:2 --cl " +
                                  q(dir / "cl.exr") + " --unreachable " + q(dir / "u.png") +
                                  " -o " + q(dir / "out.exr"));
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    CHECK_THAT(result.out, Contains("ball nose 2 mm"));
    CHECK(dir.listing() == "cl.exr\nin.exr\nout.exr\nu.png\n");
    const HeightField opened = io::read_depth_image(dir / "out.exr");
    const HeightField in = slotted_field();
    REQUIRE(opened.rows() == 40);
    REQUIRE(opened.cols() == 60);
    CHECK(opened.pixel() == Approx(0.25));
    // The ball cannot enter the slot: material is left there; the dome is cut as it is.
    CHECK(opened.at(20, 20) > in.at(20, 20) + 0.5f);
    CHECK(opened.at(20, 40) == Approx(in.at(20, 40)).margin(1e-5));
    const HeightField cl = io::read_depth_image(dir / "cl.exr");
    CHECK(cl.at(20, 40) <= in.at(20, 40) + 1e-5f);
    const HeightField heat = io::read_png(dir / "u.png");
    CHECK(heat.rows() == 40);
}

TEST_CASE("machinable: pixel size, depth, resample and a tool from a library")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", slotted_field(false));
    test::write_file(dir / "t.toml", "[[tool]]\nname = \"fine\"\nshape = \"taper\"\n"
                                     "tip_diameter = 0.25\nangle = 5\nshank_diameter = 3.175\n");
    const auto result = run_basso("-q machinable " + q(dir / "in.exr") + " --tool fine --tools " +
                                  q(dir / "t.toml") +
                                  " --size-mm 30 --depth 4 --resample 0.25 -o " + q(dir / "o.exr"));
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    const HeightField opened = io::read_depth_image(dir / "o.exr");
    CHECK(opened.cols() == 120); // 30 mm at 0.25 mm
    CHECK(opened.pixel() == Approx(0.25));
    CHECK(opened.foreground_range().span() == Approx(4.0).margin(0.05));
}

TEST_CASE("machinable errors exit 2, name the option and leave nothing behind")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", slotted_field());
    io::write_exr(dir / "nopx.exr", slotted_field(false));
    const std::string in = q(dir / "in.exr");
    const std::string out = " -o " + q(dir / "out.exr");
    struct Case {
        std::string args;
        std::string message;
    };
    const Case cases[] = {
        {in + " --tool ball:-2" + out, "--tool"},
        {in + " --tool bull:4:3" + out, "corner radius"},
        {in + " --tool vbit:4:190" + out, "--tool"},
        {in + " --tool nosuch" + out, "--tool"},
        {in + " --tool nosuch --tools " + q(dir / "missing.toml") + out, "missing.toml"},
        {in + " --tool ball:2 --resample 0" + out, "--resample"},
        {in + " --tool ball:2 --depth -1" + out, "--depth"},
        {in + " --tool ball:2 --pixel 0" + out, "--pixel"},
        {q(dir / "nopx.exr") + " --tool ball:2" + out, "--pixel"},
        {q(dir / "absent.exr") + " --tool ball:2" + out, "absent.exr"},
        {in + " --tool ball:2 -o " + q(dir / "out.txt"), "out.txt"},
        {in + " --tool ball:2 --unreachable " + q(dir / "u.exr") + out, "u.exr"},
        {in + " --tool ball:2 --pixel 1 --size-mm 3" + out, "--pixel"},
    };
    for (const Case& c : cases) {
        const auto result = run_basso("-q machinable " + c.args);
        INFO(c.args << "\n" << result.err);
        CHECK(result.exit_code == 2);
        CHECK_THAT(result.err, Contains(c.message));
        CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
        CHECK(dir.listing() == "in.exr\nnopx.exr\n");
    }
    const auto missing = run_basso("-q machinable " + in + out);
    CHECK(missing.exit_code == 2);
    CHECK_THAT(missing.err, Contains("--tool"));
}

TEST_CASE("machinable --cl writes the CL surface on every cell, background included")
{
    // A coin: a plateau 2 mm high with a rim, on a background floor (stored 0)
    // that the ball rides over beside the rim's flank.
    HeightField coin(36, 44, 0.25);
    coin.set_pixel_known(true);
    for (int r = 0; r < 36; ++r)
        for (int c = 0; c < 44; ++c) {
            const double x = (c - 22) * 0.25, y = (r - 18) * 0.25, d = std::hypot(x, y);
            const bool fg = d < 3.5;
            coin.set_foreground(r, c, fg);
            coin.at(r, c) = fg ? static_cast<float>(d > 3.0 ? 2.0 : 1.2 + 0.05 * x) : 0.0f;
        }
    test::TempDir dir;
    io::write_exr(dir / "in.exr", coin);
    for (const char* name : {"cl.exr", "cl.pfm"}) {
        const auto result =
            run_basso("-q machinable " + q(dir / "in.exr") + " --tool ball:3 --cl " +
                      q(dir / name) + " -o " + q(dir / "out.exr"));
        INFO(name << "\n" << result.err);
        REQUIRE(result.exit_code == 0);
        const HeightField expected = morph::brute_force_cl_surface(coin, tool::Cutter::ball(3.0));
        const bool exr = std::string(name) == "cl.exr";
        const HeightField cl =
            exr ? io::read_exr(dir / name, std::nullopt, io::BackgroundHeights::kept)
                : io::read_depth_image(dir / name);
        REQUIRE(cl.rows() == coin.rows());
        REQUIRE(cl.cols() == coin.cols());
        if (exr)
            CHECK(cl.mask() == coin.mask()); // the mask, for information
        else
            CHECK(cl.foreground_count() == cl.size()); // no NaN anywhere
        int raised_background = 0;
        for (int r = 0; r < coin.rows(); ++r)
            for (int c = 0; c < coin.cols(); ++c) {
                INFO(r << " " << c);
                CHECK(cl.at(r, c) == Approx(expected.at(r, c)).margin(1e-5));
                raised_background += !coin.foreground(r, c) && expected.at(r, c) > 0.1f;
            }
        CHECK(raised_background > 20); // the case the bug hid: CL > 0 off the relief
    }
}
