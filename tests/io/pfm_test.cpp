#include "basso/core/error.hpp"
#include "basso/io/pfm.hpp"
#include "image_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

using namespace basso;

namespace {
std::string pfm(const std::string& header, const std::vector<float>& values, bool big_endian)
{
    std::string s = header;
    for (float v : values) {
        std::uint32_t w = 0;
        std::memcpy(&w, &v, 4);
        for (int k = 0; k < 4; ++k) {
            const int shift = big_endian ? 8 * (3 - k) : 8 * k;
            s.push_back(static_cast<char>((w >> shift) & 0xff));
        }
    }
    return s;
}

float float_at(const std::string& bytes, std::size_t offset)
{
    float v = 0;
    std::memcpy(&v, bytes.data() + offset, 4);
    return v;
}
} // namespace

TEST_CASE("PFM reader: rows bottom to top, both byte orders", "[io][pfm]")
{
    test::TempDir dir;
    // File order: bottom row (1, 2, 3) first, then the top row (4, 5, 6).
    const std::vector<float> values = {1, 2, 3, 4, 5, 6};
    test::write_file(dir / "le.pfm", pfm("Pf\n3 2\n-1.0\n", values, false));
    test::write_file(dir / "be.pfm", pfm("Pf\n3  2\n\n1\n", values, true));
    for (const char* name : {"le.pfm", "be.pfm"}) {
        const HeightField f = io::read_pfm(dir / name);
        REQUIRE(f.rows() == 2);
        REQUIRE(f.cols() == 3);
        CHECK(f.heights() == std::vector<float>{4, 5, 6, 1, 2, 3});
        CHECK_FALSE(f.pixel_known());
    }
}

TEST_CASE("PFM reader: colour is the mean, non-finite and a level are background", "[io][pfm]")
{
    test::TempDir dir;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    test::write_file(dir / "c.pfm", pfm("PF\n2 1\n-1\n", {1, 2, 3, 9, 9, nan}, false));
    const HeightField c = io::read_pfm(dir / "c.pfm");
    CHECK(c.at(0, 0) == 2.0f);
    CHECK_FALSE(c.foreground(0, 1));
    CHECK(c.at(0, 1) == 0.0f);
    test::write_file(dir / "g.pfm", pfm("Pf\n2 2\n-1\n",
                                        {std::numeric_limits<float>::infinity(), 7, 3, 7}, false));
    CHECK(io::read_pfm(dir / "g.pfm").mask() == std::vector<std::uint8_t>{1, 1, 0, 1});
    CHECK(io::read_pfm(dir / "g.pfm", 7.0f).mask() == std::vector<std::uint8_t>{1, 0, 0, 0});
}

TEST_CASE("PFM writer: round trip, and the top row is the last in the file", "[io][pfm]")
{
    test::TempDir dir;
    const HeightField field = test::patterned_field(4, 6);
    io::write_pfm(dir / "w.pfm", field);
    const HeightField back = io::read_pfm(dir / "w.pfm");
    CHECK(back.mask() == field.mask());
    CHECK(back.heights() == field.heights());
    const std::string bytes = test::read_file(dir / "w.pfm");
    const std::string header = "Pf\n6 4\n-1.0\n";
    REQUIRE(bytes.size() == header.size() + 4 * 24);
    CHECK(bytes.substr(0, header.size()) == header);
    const std::size_t last_row = header.size() + 4 * 6 * 3;
    CHECK(float_at(bytes, last_row + 4) == field.at(0, 1));
    CHECK(std::isnan(float_at(bytes, last_row))); // (0, 0) is background
    // A chosen background value instead of NaN.
    io::write_pfm(dir / "v.pfm", field, -5.0f);
    CHECK(float_at(test::read_file(dir / "v.pfm"), last_row) == -5.0f);
    CHECK(io::read_pfm(dir / "v.pfm", -5.0f).mask() == field.mask());
}

TEST_CASE("PFM reader: bad headers, sizes and truncation are input errors", "[io][pfm]")
{
    test::TempDir dir;
    const auto fails_with = [&](const std::string& bytes, const std::string& text) {
        test::write_file(dir / "bad.pfm", bytes);
        CHECK_THROWS_WITH(io::read_pfm(dir / "bad.pfm"),
                          Catch::Contains(text) && Catch::Contains("bad.pfm"));
    };
    fails_with("P6\n3 2\n255\n", "not a PFM");
    fails_with("Pf\n0 2\n-1\n", "empty");
    fails_with("Pf\n-3 2\n-1\n", "empty");
    fails_with("Pf\n40000 2\n-1\n", "larger");
    fails_with("Pf\n100000 100000\n-1\n", "larger");
    fails_with("Pf\nthree 2\n-1\n", "width");
    fails_with("Pf\n3 2\nnan\n", "scale");
    fails_with("Pf\n3 2\n0\n", "scale");
    fails_with("Pf\n3 2\n-1", "incomplete");
    fails_with(pfm("Pf\n3 2\n-1\n", {1, 2, 3, 4, 5}, false), "truncated");
    fails_with("", "not a PFM");
    fails_with(std::string(1000, ' '), "not a PFM");
}
