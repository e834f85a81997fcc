// Damaged files must give InputError or a valid field: never a crash, a hang
// or another exception type.
#include "basso/core/error.hpp"
#include "basso/io/depth_image.hpp"
#include "image_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace basso;

namespace {

enum class Outcome { field, input_error };

/// Writes `bytes` as `name` and reads it back as a depth image.
Outcome try_read(const test::TempDir& dir, const std::string& name, const std::string& bytes)
{
    test::write_file(dir / name, bytes);
    try {
        const HeightField f = io::read_depth_image(dir / name);
        REQUIRE(f.rows() >= 1);
        REQUIRE(f.cols() >= 1);
        REQUIRE(f.size() == std::size_t(f.rows()) * std::size_t(f.cols()));
        REQUIRE(f.mask().size() == f.size());
        for (std::size_t i = 0; i < f.size(); ++i)
            REQUIRE(std::isfinite(f.heights()[i]));
        return Outcome::field;
    } catch (const InputError& e) {
        REQUIRE(std::string(e.what()).find(name) != std::string::npos);
        return Outcome::input_error;
    }
}

/// Every length up to 600 bytes, then ~60 lengths spread over the rest.
std::vector<std::size_t> cut_lengths(std::size_t size)
{
    std::vector<std::size_t> lengths;
    for (std::size_t n = 0; n < size && n <= 600; ++n)
        lengths.push_back(n);
    for (std::size_t k = 1; k < 60 && size > 600; ++k)
        lengths.push_back(600 + (size - 600) * k / 60);
    return lengths;
}

void truncations_fail_cleanly(const std::string& name, const std::string& bytes)
{
    test::TempDir dir;
    REQUIRE(try_read(dir, name, bytes) == Outcome::field);
    int errors = 0;
    for (std::size_t n : cut_lengths(bytes.size())) {
        INFO(name << " cut to " << n << " of " << bytes.size() << " bytes");
        errors += try_read(dir, name, bytes.substr(0, n)) == Outcome::input_error;
    }
    // Only a cut in trailing bytes a reader may ignore can still decode.
    CHECK(errors >= int(cut_lengths(bytes.size()).size()) - 2);
}

void corruptions_do_not_crash(const std::string& name, const std::string& bytes, std::uint32_t seed)
{
    test::TempDir dir;
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::size_t> where(0, bytes.size() - 1);
    std::uniform_int_distribution<int> value(0, 255), how_many(1, 6);
    for (int trial = 0; trial < 300; ++trial) {
        std::string broken = bytes;
        const int n = how_many(rng);
        for (int k = 0; k < n; ++k)
            broken[where(rng)] = static_cast<char>(value(rng));
        INFO(name << " trial " << trial);
        try_read(dir, name, broken);
    }
}

/// A basso-written file of `name`'s type, as bytes.
std::string written(const std::string& name, const HeightField& field)
{
    test::TempDir dir;
    io::write_height_field(dir / name, field);
    return test::read_file(dir / name);
}

HeightField sample()
{
    HeightField f = test::random_field(24, 19, 0.3, 0.5f, 9.0f, 11);
    f.set_pixel_known(true);
    for (int c = 0; c < 19; c += 4)
        f.set_foreground(3, c, false);
    f.clear_background();
    return f;
}

std::string crafted_exr()
{
    std::vector<float> z(9 * 7);
    for (std::size_t i = 0; i < z.size(); ++i)
        z[i] = float(i % 13);
    return test::make_exr(9, 7, {{"A", std::vector<float>(z.size(), 1.0f)}, {"Z", z}}, 0.5);
}

std::string crafted_png()
{
    std::vector<unsigned> samples;
    for (int i = 0; i < 10 * 8 * 2; ++i)
        samples.push_back(unsigned(i * 977 % 65536));
    return test::make_png(10, 8, 4, 16, samples);
}

} // namespace

TEST_CASE("truncated depth images are input errors", "[io][corrupt]")
{
    const HeightField f = sample();
    truncations_fail_cleanly("t.exr", written("t.exr", f));
    truncations_fail_cleanly("u.exr", crafted_exr());
    truncations_fail_cleanly("t.png", written("t.png", f));
    truncations_fail_cleanly("u.png", crafted_png());
    truncations_fail_cleanly("t.pfm", written("t.pfm", f));
}

TEST_CASE("randomly damaged depth images never crash", "[io][corrupt]")
{
    const HeightField f = sample();
    corruptions_do_not_crash("c.exr", written("c.exr", f), 1);
    corruptions_do_not_crash("d.exr", crafted_exr(), 2);
    corruptions_do_not_crash("c.png", written("c.png", f), 3);
    corruptions_do_not_crash("d.png", crafted_png(), 4);
    corruptions_do_not_crash("c.pfm", written("c.pfm", f), 5);
}

TEST_CASE("absurd sizes in EXR headers are refused", "[io][corrupt]")
{
    test::TempDir dir;
    // 1 x 40000 scan lines: over the side limit (only 1 column of data).
    std::string tall = test::make_exr(1, 2, {{"Y", {1.0f, 2.0f}}});
    CHECK(try_read(dir, "ok.exr", tall) == Outcome::field);
    // Patch the data window's max y (dataWindow is the third attribute).
    const std::string key = std::string("dataWindow\0box2i\0", 17);
    const std::size_t at = tall.find(key);
    REQUIRE(at != std::string::npos);
    std::string patched = tall;
    const std::size_t max_y = at + key.size() + 4 + 12;
    const std::uint32_t huge = 40000;
    std::memcpy(patched.data() + max_y, &huge, 4);
    CHECK(try_read(dir, "tall.exr", patched) == Outcome::input_error);
    const std::uint32_t big = 20000; // allowed by the grid limit, not by the file size
    std::memcpy(patched.data() + max_y, &big, 4);
    const std::size_t max_x = at + key.size() + 4 + 8;
    std::memcpy(patched.data() + max_x, &big, 4);
    CHECK(try_read(dir, "big.exr", patched) == Outcome::input_error);
}
