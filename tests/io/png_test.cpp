#include "basso/core/error.hpp"
#include "basso/io/png.hpp"
#include "image_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <png.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

using namespace basso;
using basso::test::make_png;

TEST_CASE("PNG reader: 8-bit grey, first row is row 0, level 0 is background", "[io][png]")
{
    test::TempDir dir;
    test::write_file(dir / "g.png", make_png(3, 2, 0, 8, {0, 1, 2, 10, 11, 255}));
    const HeightField f = io::read_png(dir / "g.png");
    REQUIRE(f.rows() == 2);
    REQUIRE(f.cols() == 3);
    CHECK(f.heights() == std::vector<float>{0, 1, 2, 10, 11, 255});
    CHECK(f.mask() == std::vector<std::uint8_t>{0, 1, 1, 1, 1, 1});
    CHECK_FALSE(f.pixel_known());
    // Another background level, and none at all.
    CHECK(io::read_png(dir / "g.png", 11.0f).mask() == std::vector<std::uint8_t>{1, 1, 1, 1, 0, 1});
    CHECK(io::read_png(dir / "g.png", std::numeric_limits<float>::quiet_NaN()).foreground_count() ==
          6);
}

TEST_CASE("PNG reader: 16-bit grey keeps raw levels", "[io][png]")
{
    test::TempDir dir;
    test::write_file(dir / "g16.png", make_png(2, 2, 0, 16, {65535, 256, 1, 40000}));
    const HeightField f = io::read_png(dir / "g16.png");
    CHECK(f.heights() == std::vector<float>{65535, 256, 1, 40000});
    CHECK(f.foreground_count() == 4);
}

TEST_CASE("PNG reader: alpha 0 is background, colour is the mean of RGB", "[io][png]")
{
    test::TempDir dir;
    test::write_file(dir / "ga.png", make_png(2, 1, 4, 8, {50, 255, 60, 0}));
    const HeightField ga = io::read_png(dir / "ga.png");
    CHECK(ga.mask() == std::vector<std::uint8_t>{1, 0});
    CHECK(ga.at(0, 0) == 50.0f);
    test::write_file(dir / "rgb.png", make_png(2, 1, 2, 8, {30, 60, 90, 7, 7, 7}));
    CHECK(io::read_png(dir / "rgb.png").heights() == std::vector<float>{60, 7});
    test::write_file(dir / "rgba.png",
                     make_png(2, 1, 6, 16, {1000, 2000, 3000, 65535, 9, 9, 9, 0}));
    const HeightField rgba = io::read_png(dir / "rgba.png");
    CHECK(rgba.at(0, 0) == 2000.0f);
    CHECK(rgba.mask() == std::vector<std::uint8_t>{1, 0});
}

TEST_CASE("PNG writer maps lo..hi to 0..max and round-trips", "[io][png]")
{
    test::TempDir dir;
    HeightField f(2, 3, 0.1);
    f.heights() = {0.0f, 0.5f, 1.0f, 2.0f, -1.0f, 0.25f};
    f.set_foreground(1, 2, false);
    io::write_png16(dir / "w16.png", f, 0.0, 1.0);
    const HeightField b16 = io::read_png(dir / "w16.png");
    // 0 -> 0 (reads as background), 0.5 -> 32768, above hi / below lo clamp.
    CHECK(b16.heights() == std::vector<float>{0, 32768, 65535, 65535, 0, 0});
    CHECK(b16.mask() == std::vector<std::uint8_t>{0, 1, 1, 1, 0, 0});
    io::write_png(dir / "w8.png", f, 8, -1.0, 1.0);
    const HeightField b8 = io::read_png(dir / "w8.png");
    CHECK(b8.heights() == std::vector<float>{128, 191, 255, 255, 0, 0});

    // A larger field: every level survives a 16-bit round trip.
    HeightField big = test::random_field(40, 33, 1.0, 1.0f, 65535.0f, 7);
    for (float& h : big.heights())
        h = std::round(h);
    io::write_png16(dir / "big.png", big, 0.0, 65535.0);
    CHECK(io::read_png(dir / "big.png").heights() == big.heights());
}

TEST_CASE("PNG writer rejects bad arguments and leaves no file", "[io][png]")
{
    test::TempDir dir;
    HeightField f(2, 2);
    CHECK_THROWS_AS(io::write_png(dir / "a.png", f, 12, 0, 1), InputError);
    CHECK_THROWS_AS(io::write_png(dir / "a.png", f, 8, 1, 1), InputError);
    CHECK_THROWS_AS(io::write_png(dir / "a.png", f, 8, 0, std::nan("")), InputError);
    CHECK_THROWS_AS(io::write_png(dir / "a.png", HeightField(), 8, 0, 1), InputError);
    CHECK_THROWS_AS(io::write_rgb_png(dir / "a.png", 2, 2, std::vector<std::uint8_t>(11)),
                    InputError);
    CHECK_THROWS_AS(io::write_rgb_png(dir / "a.png", 0, 2, {}), InputError);
    CHECK(dir.listing().empty());
}

TEST_CASE("RGB PNG writes rows top first", "[io][png]")
{
    test::TempDir dir;
    // 2x2: top row red-ish grey 30, bottom row 90 (as RGB with equal channels).
    const std::vector<std::uint8_t> rgb = {30, 30, 30, 30, 30, 30, 90, 90, 90, 90, 90, 90};
    io::write_rgb_png(dir / "p.png", 2, 2, rgb);
    const HeightField f = io::read_png(dir / "p.png");
    CHECK(f.heights() == std::vector<float>{30, 30, 90, 90});
}

namespace {

/// The file's samples as libpng itself decodes them (no transforms: 16-bit
/// samples stay big-endian byte pairs), and its header.
struct Decoded {
    png_uint_32 width = 0, height = 0;
    int bit_depth = 0, colour_type = -1;
    std::vector<std::uint8_t> bytes;
};

/// libpng's part of decode_with_libpng. libpng reports errors by longjmp:
/// this frame holds plain data only, the buffers are the caller's (a vector
/// made here would leak when a damaged file jumps out of it).
bool read_raw_png(std::FILE* file, Decoded& d, std::vector<png_bytep>& rows)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) { // a damaged file
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_init_io(png, file);
    png_read_info(png, info);
    d.width = png_get_image_width(png, info);
    d.height = png_get_image_height(png, info);
    d.bit_depth = png_get_bit_depth(png, info);
    d.colour_type = png_get_color_type(png, info);
    const std::size_t row = png_get_rowbytes(png, info);
    d.bytes.resize(row * d.height);
    rows.resize(d.height);
    for (png_uint_32 r = 0; r < d.height; ++r)
        rows[r] = d.bytes.data() + r * row;
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

Decoded decode_with_libpng(const std::filesystem::path& path)
{
    Decoded d;
    std::vector<png_bytep> rows;
    std::FILE* file = std::fopen(path.c_str(), "rb");
    REQUIRE(file);
    const bool read = read_raw_png(file, d, rows);
    std::fclose(file);
    if (!read) { // nothing decoded
        d.bytes.clear();
        d.colour_type = -1;
    }
    return d;
}

} // namespace

TEST_CASE("libpng decodes every written sample exactly (RGB, 8- and 16-bit grey)", "[io][png]")
{
    test::TempDir dir;
    std::mt19937 rng(1225);
    for (int trial = 0; trial < 12; ++trial) {
        const int width = 1 + static_cast<int>(rng() % 300),
                  height = 1 + static_cast<int>(rng() % 40);
        INFO("trial " << trial << ": " << width << " x " << height);
        // Smooth rows and noisy ones: runs the compressor matches, and bytes it cannot.
        std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3);
        for (std::size_t i = 0; i < rgb.size(); ++i)
            rgb[i] =
                trial % 2 ? static_cast<std::uint8_t>(rng()) : static_cast<std::uint8_t>(i / 7);
        io::write_rgb_png(dir / "c.png", width, height, rgb);
        const Decoded c = decode_with_libpng(dir / "c.png");
        CHECK(c.width == static_cast<png_uint_32>(width));
        CHECK(c.height == static_cast<png_uint_32>(height));
        CHECK(c.bit_depth == 8);
        CHECK(c.colour_type == PNG_COLOR_TYPE_RGB);
        CHECK(c.bytes == rgb);

        HeightField f(height, width, 0.1);
        for (float& h : f.heights())
            h = static_cast<float>(rng() % 65536);
        io::write_png16(dir / "g16.png", f, 0.0, 65535.0);
        const Decoded g = decode_with_libpng(dir / "g16.png");
        CHECK(g.bit_depth == 16);
        CHECK(g.colour_type == PNG_COLOR_TYPE_GRAY);
        REQUIRE(g.bytes.size() == f.size() * 2);
        int wrong = 0;
        for (std::size_t i = 0; i < f.size(); ++i)
            wrong += (g.bytes[2 * i] << 8 | g.bytes[2 * i + 1]) != static_cast<int>(f.heights()[i]);
        CHECK(wrong == 0);
    }
}

TEST_CASE("a written PNG cut short or with a flipped byte is refused by libpng's checks",
          "[io][png]")
{
    test::TempDir dir;
    std::vector<std::uint8_t> rgb(64 * 16 * 3);
    for (std::size_t i = 0; i < rgb.size(); ++i)
        rgb[i] = static_cast<std::uint8_t>(i * 31);
    io::write_rgb_png(dir / "p.png", 64, 16, rgb);
    REQUIRE(decode_with_libpng(dir / "p.png").bytes == rgb);
    std::string bytes = test::read_file(dir / "p.png");
    // A flipped byte in the compressed data: the chunk's CRC no longer holds.
    std::string flipped = bytes;
    flipped[60] = static_cast<char>(flipped[60] ^ 0x10);
    test::write_file(dir / "flipped.png", flipped);
    CHECK(decode_with_libpng(dir / "flipped.png").colour_type == -1);
    CHECK_THROWS_AS(io::read_png(dir / "flipped.png"), InputError);
    bytes.resize(bytes.size() / 2);
    test::write_file(dir / "short.png", bytes);
    CHECK_THROWS_AS(io::read_png(dir / "short.png"), InputError);
}

TEST_CASE("PNG reader: absurd and broken headers are input errors", "[io][png]")
{
    test::TempDir dir;
    test::write_file(dir / "not.png", "GIF89a....");
    CHECK_THROWS_WITH(io::read_png(dir / "not.png"), Catch::Contains("not a PNG"));
    // A 40000-wide IHDR: bigger than basso accepts.
    std::string wide = make_png(1, 1, 0, 8, {5});
    const std::string ihdr =
        std::string("\x00\x00\x9c\x40\x00\x00\x00\x01\x08\x00\x00\x00\x00", 13);
    wide = wide.substr(0, 8) + test::png_chunk("IHDR", ihdr) + wide.substr(8 + 25);
    test::write_file(dir / "wide.png", wide);
    CHECK_THROWS_AS(io::read_png(dir / "wide.png"), InputError);
    // A 20000x20000 image claimed in a file of a few dozen bytes.
    std::string huge = make_png(1, 1, 0, 8, {5});
    const std::string ihdr2 =
        std::string("\x00\x00\x4e\x20\x00\x00\x4e\x20\x08\x00\x00\x00\x00", 13);
    huge = huge.substr(0, 8) + test::png_chunk("IHDR", ihdr2) + huge.substr(8 + 25);
    test::write_file(dir / "huge.png", huge);
    CHECK_THROWS_WITH(io::read_png(dir / "huge.png"), Catch::Contains("impossible"));
}
