#include "basso/core/error.hpp"
#include "basso/io/png.hpp"
#include "basso/io/preview.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace basso;

namespace {
/// A plane z = sx·X + sy·Y (X east, Y north), in mm.
HeightField plane(int rows, int cols, double pixel, double sx, double sy)
{
    HeightField f(rows, cols, pixel);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            f.at(r, c) = float(sx * f.x_of(c) + sy * f.y_of(r));
    return f;
}

/// The shading rule of render_shaded cell by cell, as plainly as it reads:
/// the reference its row-wise loop must match byte for byte.
std::array<std::uint8_t, 3> shaded_cell(const HeightField& f, int r, int c,
                                        const io::PreviewOptions& o)
{
    if (!f.foreground(r, c))
        return o.background;
    const auto usable = [&](int rr, int cc) {
        return rr >= 0 && cc >= 0 && rr < f.rows() && cc < f.cols() && f.foreground(rr, cc);
    };
    const auto slope = [&](int dr, int dc) { // towards increasing coordinate
        const bool ahead = usable(r + dr, c + dc), behind = usable(r - dr, c - dc);
        const double here = f.at(r, c);
        if (ahead && behind)
            return (f.at(r + dr, c + dc) - f.at(r - dr, c - dc)) / (2.0 * f.pixel());
        if (ahead)
            return (f.at(r + dr, c + dc) - here) / f.pixel();
        if (behind)
            return (here - f.at(r - dr, c - dc)) / f.pixel();
        return 0.0;
    };
    const double e = o.light_elevation_deg * std::acos(-1.0) / 180.0;
    const double flat = std::cos(e) / std::sqrt(2.0);
    const double dzdx = o.vertical_exaggeration * slope(0, 1);
    const double dzdy = o.vertical_exaggeration * slope(-1, 0);
    double lambert =
        (dzdx * flat - dzdy * flat + std::sin(e)) / std::sqrt(dzdx * dzdx + dzdy * dzdy + 1.0);
    if (!std::isfinite(lambert))
        lambert = 0.0;
    const double shade = o.ambient + (1.0 - o.ambient) * std::max(0.0, lambert);
    std::array<std::uint8_t, 3> out{};
    for (int ch = 0; ch < 3; ++ch)
        out[ch] =
            static_cast<std::uint8_t>(std::clamp(std::lround(o.material[ch] * shade), 0L, 255L));
    return out;
}

int brightness(const io::Image& image, int r, int c)
{
    const std::size_t i = (std::size_t(r) * image.width + c) * 3;
    return image.rgb[i] + image.rgb[i + 1] + image.rgb[i + 2];
}
} // namespace

TEST_CASE("preview has one pixel per cell and a neutral background", "[io][preview]")
{
    HeightField f(5, 8, 1.0, 2.0f);
    f.set_foreground(2, 3, false);
    io::PreviewOptions options;
    const io::Image image = io::render_shaded(f, options);
    CHECK(image.width == 8);
    CHECK(image.height == 5);
    CHECK(image.rgb.size() == 5 * 8 * 3);
    const std::size_t bg = (2 * 8 + 3) * 3;
    CHECK(image.rgb[bg] == options.background[0]);
    CHECK(image.rgb[bg + 2] == options.background[2]);
    // Flat ground: ambient + (1 - ambient) * sin(45 deg) of the material.
    const double shade = 0.25 + 0.75 * std::sin(std::acos(-1.0) / 4);
    CHECK(std::abs(image.rgb[0] - 230 * shade) <= 1.0);
}

TEST_CASE("a slope facing north-west is lit, one facing south-east is dark", "[io][preview]")
{
    // Facing north-west: the ground falls towards the north-west.
    const HeightField nw = plane(9, 9, 0.5, 0.3, -0.3);
    const HeightField se = plane(9, 9, 0.5, -0.3, 0.3);
    const HeightField flat = plane(9, 9, 0.5, 0.0, 0.0);
    const int lit = brightness(io::render_shaded(nw), 4, 4);
    const int dark = brightness(io::render_shaded(se), 4, 4);
    const int level = brightness(io::render_shaded(flat), 4, 4);
    CHECK(lit > level);
    CHECK(level > dark);
    // Exaggeration steepens the slopes: the dark side gets darker.
    io::PreviewOptions steep;
    steep.vertical_exaggeration = 3.0;
    CHECK(brightness(io::render_shaded(se, steep), 4, 4) < dark);
    // Edges use one-sided differences: the corner is as bright as the middle.
    CHECK(brightness(io::render_shaded(nw), 0, 0) == lit);
}

TEST_CASE("the shading equals the cell-by-cell rule on random fields with holes", "[io][preview]")
{
    std::mt19937 rng(20261225);
    std::uniform_real_distribution<double> height(-3.0, 0.0), unit(0.0, 1.0);
    for (int trial = 0; trial < 40; ++trial) {
        const int rows = 1 + static_cast<int>(rng() % 23), cols = 1 + static_cast<int>(rng() % 29);
        HeightField f(rows, cols, 0.05 + 0.5 * unit(rng));
        const double holes = unit(rng) * 0.5;
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c) {
                f.at(r, c) = static_cast<float>(height(rng));
                f.set_foreground(r, c, unit(rng) >= holes);
            }
        io::PreviewOptions o;
        o.vertical_exaggeration = 0.5 + 8.0 * unit(rng);
        o.ambient = unit(rng);
        o.light_elevation_deg = 10.0 + 70.0 * unit(rng);
        o.material = {static_cast<std::uint8_t>(rng() % 256), 255, 0};
        const io::Image image = io::render_shaded(f, o);
        int differing = 0;
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c) {
                const auto want = shaded_cell(f, r, c, o);
                const std::size_t i = (static_cast<std::size_t>(r) * cols + c) * 3;
                differing += !std::equal(want.begin(), want.end(), image.rgb.begin() + i);
            }
        INFO("trial " << trial << ": " << rows << " x " << cols);
        CHECK(differing == 0);
    }
}

TEST_CASE("side_by_side places images next to each other", "[io][preview]")
{
    io::Image a{2, 3, std::vector<std::uint8_t>(2 * 3 * 3, 10)};
    io::Image b{4, 1, std::vector<std::uint8_t>(4 * 1 * 3, 200)};
    const io::Image both = io::side_by_side(a, b, 1, {0, 0, 0});
    CHECK(both.width == 7);
    CHECK(both.height == 3);
    REQUIRE(both.rgb.size() == 7 * 3 * 3);
    CHECK(both.rgb[0] == 10);
    CHECK(both.rgb[2 * 3] == 0);       // the gap
    CHECK(both.rgb[3 * 3] == 200);     // b starts after the gap
    CHECK(both.rgb[(7 + 3) * 3] == 0); // under b: fill
    CHECK(io::side_by_side(a, io::Image{}).width == 2);
}

TEST_CASE("preview PNG is written and rejects bad options", "[io][preview]")
{
    test::TempDir dir;
    const HeightField f = test::random_field(12, 20, 0.5, 0.0f, 1.0f, 5);
    io::write_preview_png(dir / "p.png", f);
    const HeightField back = io::read_png(dir / "p.png");
    CHECK(back.rows() == 12);
    CHECK(back.cols() == 20);
    io::PreviewOptions bad;
    bad.vertical_exaggeration = 0.0;
    CHECK_THROWS_AS(io::render_shaded(f, bad), InputError);
    bad = {};
    bad.ambient = std::nan("");
    CHECK_THROWS_AS(io::write_preview_png(dir / "q.png", f, bad), InputError);
    CHECK_THROWS_AS(io::render_shaded(HeightField()), InputError);
    CHECK(dir.listing() == "p.png\n");
}
