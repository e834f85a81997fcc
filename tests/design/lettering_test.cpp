// Lettering (design/outline.hpp, font.hpp, legend.hpp): glyph height fields
// against brute force on the font's own outlines, text on an arc.
#include "basso/core/error.hpp"
#include "basso/design/legend.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace basso;
using namespace basso::design;

namespace {
const char* serif = "Nimbus Roman";
}

TEST_CASE("glyph height fields equal brute-force distance and winding on the font's outlines")
{
    const Font font(serif);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const std::string letters = "ABGOQRSaegk&8@";
    for (int trial = 0; trial < 12; ++trial) {
        const std::string text(1, letters[rng() % letters.size()]);
        const double cap = 1.0 + 3.0 * u(rng), pixel = 0.02 + 0.05 * u(rng);
        const double height = 0.1 + 0.4 * u(rng),
                     wall = height * std::tan((5 + 40 * u(rng)) * std::numbers::pi / 180);
        const ShapedText shaped = font.shape(text, cap, 0.0, pixel / 10);
        REQUIRE(shaped.glyphs.size() == 1);
        const Outline& outline = shaped.glyphs[0].outline;
        REQUIRE(!outline.contours.empty());
        const GridWindow g{-0.5 - u(rng) * pixel, cap * 1.3 + u(rng) * pixel, pixel,
                           static_cast<int>(cap * 1.6 / pixel),
                           static_cast<int>(cap * 1.6 / pixel)};
        std::vector<float> out(static_cast<std::size_t>(g.rows * g.cols), 0.0f);
        rasterize_outline(outline, height, wall, g, out);
        int inside = 0;
        for (int r = 0; r < g.rows; ++r)
            for (int c = 0; c < g.cols; ++c) {
                const Point2 p{g.x0 + (c + 0.5) * pixel, g.y0 - (r + 0.5) * pixel};
                const double s = signed_distance(outline, p);
                const double want = wall_profile(s, height, wall, pixel);
                inside += s > 0;
                REQUIRE(out[static_cast<std::size_t>(r * g.cols + c)] == Approx(want).margin(1e-6));
            }
        CHECK(inside > 0);
    }
}

TEST_CASE("the wall profile is flat on top, drafted, and averages the ramp over a cell")
{
    const double h = 0.3, wall = 0.1, p = 0.02;
    CHECK(wall_profile(0.5, h, wall, p) == Approx(h));
    CHECK(wall_profile(-0.5, h, wall, p) == 0.0);
    // mid-wall: the ramp is linear there, so the average is the value
    CHECK(wall_profile(-0.05, h, wall, p) == Approx(0.15));
    // a vertical wall: the covered fraction of the cell
    CHECK(wall_profile(0.005, h, 0.0, p) == Approx(0.75 * h));
    // brute-force average
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.15, 0.05);
    for (int i = 0; i < 50; ++i) {
        const double s = u(rng);
        double sum = 0;
        const int n = 20000;
        for (int k = 0; k < n; ++k) {
            const double x = s - 0.5 * p + (k + 0.5) * p / n;
            sum += std::clamp(h * (x + wall) / wall, 0.0, h);
        }
        CHECK(wall_profile(s, h, wall, p) == Approx(sum / n).margin(1e-7));
    }
}

TEST_CASE("shaping applies kerning and letter spacing")
{
    const Font font(serif);
    const ShapedText av = font.shape("AV", 3.0, 0.0, 0.001);
    const ShapedText a = font.shape("A", 3.0, 0.0, 0.001), v = font.shape("V", 3.0, 0.0, 0.001);
    CHECK(av.advance < a.advance + v.advance - 0.01); // kerned pair
    const ShapedText spaced = font.shape("AV", 3.0, 0.25, 0.001);
    CHECK(spaced.advance == Approx(av.advance + 0.25));
    // the cap height is the height of H
    const ShapedText h = font.shape("H", 3.0, 0.0, 0.001);
    double top = -1e9, bottom = 1e9;
    for (const auto& c : h.glyphs[0].outline.contours)
        for (const Point2& p : c)
            top = std::max(top, p.y), bottom = std::min(bottom, p.y);
    CHECK(top == Approx(3.0).margin(1e-9));
    CHECK(bottom == Approx(0.0).margin(1e-9));
}

TEST_CASE("arc text keeps each baseline on the radius and advances along the arc as shaped")
{
    const Font font(serif);
    for (const TextDirection direction :
         {TextDirection::clockwise, TextDirection::counterclockwise}) {
        LegendSpec spec;
        spec.text = "BASSO AVE MMXXVI";
        spec.radius_mm = 15.0;
        spec.cap_height_mm = 2.2;
        spec.letter_spacing_mm = 0.15;
        spec.direction = direction;
        spec.angle_deg = direction == TextDirection::clockwise ? 90 : 270;
        const ShapedText shaped = font.shape(spec.text, 2.2, 0.15, 0.002);
        const LaidOutLegend laid = lay_out_legend(spec, font, 0.002, "test");
        REQUIRE(laid.glyphs.size() == shaped.glyphs.size());
        const double sign = direction == TextDirection::clockwise ? -1 : 1;
        for (std::size_t i = 0; i < laid.glyphs.size(); ++i) {
            const PlacedGlyph& g = laid.glyphs[i];
            CHECK(std::hypot(g.baseline_mid.x, g.baseline_mid.y) == Approx(15.0).margin(0.01));
            // the baseline is the tangent there
            const double theta = std::atan2(g.baseline_mid.y, g.baseline_mid.x);
            CHECK(std::remainder(g.baseline_angle - theta - sign * std::numbers::pi / 2,
                                 2 * std::numbers::pi) == Approx(0.0).margin(1e-9));
            if (i == 0)
                continue;
            const PlacedGlyph& prev = laid.glyphs[i - 1];
            const double turn = std::remainder(
                theta - std::atan2(prev.baseline_mid.y, prev.baseline_mid.x), 2 * std::numbers::pi);
            const double shaped_step =
                0.5 * (shaped.glyphs[i - 1].advance + shaped.glyphs[i].advance);
            CHECK(sign * turn * 15.0 == Approx(shaped_step).margin(0.01));
        }
        // centred on its angle, reading left to right (x grows for both)
        CHECK(laid.glyphs.front().baseline_mid.x < laid.glyphs.back().baseline_mid.x);
        for (const PlacedGlyph& g : laid.glyphs) {
            const double theta = std::atan2(g.baseline_mid.y, g.baseline_mid.x);
            const double want = spec.angle_deg * std::numbers::pi / 180 +
                                sign * (g.arc_position - 0.5 * shaped.advance) / 15.0;
            CHECK(std::remainder(theta - want, 2 * std::numbers::pi) == Approx(0.0).margin(1e-9));
        }
        CHECK(laid.span_deg == Approx(shaped.advance / 15.0 * 180 / std::numbers::pi));
    }
}

TEST_CASE("glyphs are placed rigidly: outlines keep their shape")
{
    const Font font(serif);
    LegendSpec spec;
    spec.text = "RQ";
    spec.radius_mm = 10.0;
    const ShapedText shaped = font.shape(spec.text, spec.cap_height_mm, 0.0, 0.002);
    const LaidOutLegend laid = lay_out_legend(spec, font, 0.002, "test");
    for (std::size_t i = 0; i < laid.glyphs.size(); ++i) {
        const auto& a = shaped.glyphs[i].outline.contours;
        const auto& b = laid.glyphs[i].outline.contours;
        REQUIRE(a.size() == b.size());
        // distances between points are preserved
        for (std::size_t k = 0; k < a.size(); ++k)
            for (std::size_t j = 1; j < a[k].size(); j += 7)
                CHECK(
                    std::hypot(b[k][j].x - b[k][0].x, b[k][j].y - b[k][0].y) ==
                    Approx(std::hypot(a[k][j].x - a[k][0].x, a[k][j].y - a[k][0].y)).margin(1e-9));
    }
}

TEST_CASE("lettering errors: a missing font, an empty legend, a legend longer than its arc")
{
    CHECK(test::error_source([] { Font("No Such Family Basso", "job.toml: coin.legend[1]"); }) ==
          "job.toml: coin.legend[1]");
    CHECK(test::error_source([] { Font("/nonexistent/font.otf"); }) == "font");
    const Font font(serif);
    LegendSpec spec;
    spec.radius_mm = 10;
    spec.text = "   ";
    CHECK(test::error_source([&] { lay_out_legend(spec, font, 0.01, "legend"); }) == "legend");
    spec.text = "A LEGEND FAR TOO LONG FOR A SMALL ARC ON THE COIN";
    spec.max_arc_deg = 120;
    try {
        lay_out_legend(spec, font, 0.01, "legend");
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.location() == "text");
        CHECK(std::string(e.what()).find("more than its arc") != std::string::npos);
    }
    spec.max_arc_deg = 360;
    spec.radius_mm = 2;
    CHECK(test::error_source([&] { lay_out_legend(spec, font, 0.01, "legend"); }) == "legend");
    // a file by path works; fontconfig names with a style too
    CHECK(Font("DejaVu Serif:bold").family() == "DejaVu Serif");
    CHECK(Font(Font(serif).file()).family() == "Nimbus Roman");
}

TEST_CASE("straight text is centred on its position along its direction")
{
    const Font font(serif);
    LegendSpec spec;
    spec.text = "FIVE CENTS";
    spec.layout = LegendLayout::straight;
    spec.x_mm = 1.5;
    spec.y_mm = -4.0;
    spec.rotation_deg = 30;
    const ShapedText shaped = font.shape(spec.text, spec.cap_height_mm, 0.0, 0.002);
    const LaidOutLegend laid = lay_out_legend(spec, font, 0.002, "test");
    const double a = 30 * std::numbers::pi / 180;
    for (std::size_t i = 0; i < laid.glyphs.size(); ++i) {
        const PlacedGlyph& g = laid.glyphs[i];
        const double s =
            shaped.glyphs[i].pen_x + 0.5 * shaped.glyphs[i].advance - 0.5 * shaped.advance;
        CHECK(g.baseline_mid.x == Approx(1.5 + s * std::cos(a)).margin(1e-9));
        CHECK(g.baseline_mid.y == Approx(-4.0 + s * std::sin(a)).margin(1e-9));
        CHECK(g.baseline_angle == Approx(a));
    }
    CHECK(laid.span_deg == 0.0);
}
