#include "basso/core/error.hpp"
#include "basso/io/exr.hpp"
#include "image_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace basso;
using basso::test::ExrChannel;
using basso::test::make_exr;

namespace {
/// Row r, column c of a 3-wide, 2-high image: 10 r + c.
std::vector<float> ramp(int width, int height, float offset = 0.0f)
{
    std::vector<float> v;
    for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c)
            v.push_back(offset + 10.0f * static_cast<float>(r) + static_cast<float>(c));
    return v;
}
} // namespace

TEST_CASE("EXR round trip keeps heights, mask and pixel size", "[io][exr]")
{
    test::TempDir dir;
    const HeightField field = test::patterned_field(7, 5);
    io::write_exr(dir / "a.exr", field);
    const HeightField back = io::read_exr(dir / "a.exr");
    REQUIRE(back.rows() == 7);
    REQUIRE(back.cols() == 5);
    CHECK(back.pixel_known());
    CHECK(back.pixel() == 0.25);
    CHECK(back.mask() == field.mask());
    CHECK(back.heights() == field.heights()); // FLOAT: exact; background 0
    CHECK(dir.listing() == "a.exr\n");
}

TEST_CASE("EXR without a stated pixel size reads as unknown", "[io][exr]")
{
    test::TempDir dir;
    HeightField field(3, 4, 2.0, 1.5f);
    io::write_exr(dir / "b.exr", field);
    const HeightField back = io::read_exr(dir / "b.exr");
    CHECK_FALSE(back.pixel_known());
    CHECK(back.pixel() == 1.0);
    CHECK(back.foreground_count() == 12);
}

TEST_CASE("EXR reader: the first scan line is row 0 and Z wins", "[io][exr]")
{
    test::TempDir dir;
    // Channels sorted by name; Z must be chosen over R and Y.
    test::write_file(
        dir / "z.exr",
        make_exr(3, 2, {{"R", ramp(3, 2, 100.0f)}, {"Y", ramp(3, 2, 200.0f)}, {"Z", ramp(3, 2)}},
                 0.5, -7));
    const HeightField f = io::read_exr(dir / "z.exr");
    REQUIRE(f.rows() == 2);
    REQUIRE(f.cols() == 3);
    CHECK(f.at(0, 0) == 0.0f);
    CHECK(f.at(0, 2) == 2.0f);
    CHECK(f.at(1, 0) == 10.0f);
    CHECK(f.pixel() == 0.5);
    CHECK(f.pixel_known());
}

TEST_CASE("EXR channel choice: Y, then R, then the only channel", "[io][exr]")
{
    test::TempDir dir;
    test::write_file(
        dir / "y.exr",
        make_exr(3, 2, {{"B", ramp(3, 2, 50)}, {"R", ramp(3, 2, 100)}, {"Y", ramp(3, 2, 200)}}));
    CHECK(io::read_exr(dir / "y.exr").at(0, 0) == 200.0f);
    test::write_file(
        dir / "r.exr",
        make_exr(3, 2, {{"B", ramp(3, 2, 50)}, {"G", ramp(3, 2, 70)}, {"R", ramp(3, 2, 100)}}));
    CHECK(io::read_exr(dir / "r.exr").at(1, 1) == 111.0f);
    test::write_file(dir / "depth.exr", make_exr(3, 2, {{"depth.V", ramp(3, 2, 5)}}));
    CHECK(io::read_exr(dir / "depth.exr").at(1, 2) == 17.0f);
    test::write_file(dir / "two.exr", make_exr(3, 2, {{"G", ramp(3, 2)}, {"depth", ramp(3, 2)}}));
    try {
        io::read_exr(dir / "two.exr");
        FAIL("expected InputError");
    } catch (const InputError& e) {
        const std::string what = e.what();
        CHECK(what.find("two.exr") != std::string::npos);
        CHECK(what.find("G, depth") != std::string::npos);
    }
}

TEST_CASE("EXR: non-finite values, A channel and a background level", "[io][exr]")
{
    test::TempDir dir;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<float> alpha = {1, 1, 0, 1, 0.4f, 1};
    std::vector<float> z = {nan, 1, 2, inf, 4, 5};
    test::write_file(dir / "m.exr", make_exr(3, 2, {{"A", alpha}, {"Z", z}}));
    const HeightField f = io::read_exr(dir / "m.exr");
    CHECK(f.mask() == std::vector<std::uint8_t>{0, 1, 0, 0, 0, 1});
    CHECK(f.at(0, 0) == 0.0f); // background stored as 0
    CHECK(f.at(0, 2) == 0.0f);
    CHECK(f.at(1, 2) == 5.0f);
    const HeightField g = io::read_exr(dir / "m.exr", 5.0f);
    CHECK(g.foreground_count() == 1);
    // A alone is the height channel, not a mask.
    test::write_file(dir / "a.exr", make_exr(3, 2, {{"A", ramp(3, 2)}}));
    CHECK(io::read_exr(dir / "a.exr").foreground_count() == 6);
}

TEST_CASE("EXR: bad pixel attribute, missing and non-EXR files", "[io][exr]")
{
    test::TempDir dir;
    test::write_file(dir / "nan.exr",
                     make_exr(2, 2, {{"Y", ramp(2, 2)}}, std::numeric_limits<double>::quiet_NaN()));
    CHECK_THROWS_AS(io::read_exr(dir / "nan.exr"), InputError);
    test::write_file(dir / "zero.exr", make_exr(2, 2, {{"Y", ramp(2, 2)}}, 0.0));
    CHECK_THROWS_WITH(io::read_exr(dir / "zero.exr"), Catch::Contains("bassoPixelMm"));
    CHECK_THROWS_WITH(io::read_exr(dir / "none.exr"), Catch::Contains("not found"));
    test::write_file(dir / "text.exr", "hello, I am not an image\n");
    CHECK_THROWS_WITH(io::read_exr(dir / "text.exr"), Catch::Contains("text.exr"));
    test::write_file(dir / "empty.exr", "");
    CHECK_THROWS_AS(io::read_exr(dir / "empty.exr"), InputError);
}

TEST_CASE("EXR writer refuses an empty field and leaves no file", "[io][exr]")
{
    test::TempDir dir;
    CHECK_THROWS_AS(io::write_exr(dir / "e.exr", HeightField()), InputError);
    CHECK_THROWS_AS(io::write_exr(dir / "missing" / "e.exr", HeightField(2, 2)), InputError);
    CHECK(dir.listing().empty());
}
