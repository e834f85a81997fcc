// Coin faces (design/coin.hpp): beads, the rim's draft, composition order.
#include "basso/core/error.hpp"
#include "basso/design/coin.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace basso;
using namespace basso::design;

namespace {

double radius_of(const HeightField& f, int r, int c)
{
    const double x = f.x_of(c) - 0.5 * f.width_mm(), y = f.y_of(r) - 0.5 * f.height_mm();
    return std::hypot(x, y);
}

/// Connected components of a mask (4-neighbours), brute force flood fill.
int components(const std::vector<std::uint8_t>& mask, int rows, int cols)
{
    std::vector<std::uint8_t> seen(mask.size(), 0);
    int count = 0;
    for (std::size_t start = 0; start < mask.size(); ++start) {
        if (!mask[start] || seen[start])
            continue;
        ++count;
        std::vector<std::size_t> stack{start};
        seen[start] = 1;
        while (!stack.empty()) {
            const std::size_t k = stack.back();
            stack.pop_back();
            const int r = static_cast<int>(k) / cols, c = static_cast<int>(k) % cols;
            const int nr[4] = {r - 1, r + 1, r, r}, nc[4] = {c, c, c - 1, c + 1};
            for (int i = 0; i < 4; ++i) {
                if (nr[i] < 0 || nc[i] < 0 || nr[i] >= rows || nc[i] >= cols)
                    continue;
                const std::size_t j = static_cast<std::size_t>(nr[i] * cols + nc[i]);
                if (mask[j] && !seen[j])
                    seen[j] = 1, stack.push_back(j);
            }
        }
    }
    return count;
}

/// A dome portrait, 100 x 100 cells, highest point 5 (arbitrary units).
HeightField dome()
{
    HeightField p(100, 100, 1.0, 0.0f);
    for (int r = 0; r < 100; ++r)
        for (int c = 0; c < 100; ++c) {
            const double q = 1 - (std::pow(r - 49.5, 2) + std::pow(c - 49.5, 2)) / (45.0 * 45.0);
            p.set_foreground(r, c, q > 0);
            p.at(r, c) = q > 0 ? static_cast<float>(5 * std::sqrt(q)) : 0.0f;
        }
    return p;
}

} // namespace

TEST_CASE("beads: count or spacing, evenly spaced on their circle")
{
    std::mt19937 rng(5);
    for (int trial = 0; trial < 4; ++trial) {
        CoinSpec spec;
        spec.diameter_mm = 20 + static_cast<double>(rng() % 10);
        spec.pixel_mm = 0.05;
        spec.beads.diameter_mm = 0.6;
        if (trial % 2 == 0)
            spec.beads.count = 40 + static_cast<int>(rng() % 30);
        else
            spec.beads.spacing_mm = 1.0 + 0.1 * static_cast<double>(rng() % 5);
        const CoinFace face = compose_coin(spec, {}, "test");
        const BeadLayout layout = bead_layout(spec.beads, face.bead_radius_mm);
        if (trial % 2 == 0)
            CHECK(layout.count == spec.beads.count);
        else
            CHECK(layout.count ==
                  std::lround(2 * std::numbers::pi * face.bead_radius_mm / spec.beads.spacing_mm));
        REQUIRE(static_cast<int>(face.bead_centres.size()) == layout.count);
        for (std::size_t i = 0; i < face.bead_centres.size(); ++i) {
            const Point2 a = face.bead_centres[i],
                         b = face.bead_centres[(i + 1) % face.bead_centres.size()];
            CHECK(std::hypot(a.x, a.y) == Approx(face.bead_radius_mm));
            const double chord =
                2 * face.bead_radius_mm * std::sin(layout.spacing_mm / face.bead_radius_mm / 2);
            CHECK(std::hypot(b.x - a.x, b.y - a.y) == Approx(chord));
        }
        // one separate dome per bead, inside the rim's foot
        CHECK(components(face.masks.beads, face.heights.rows(), face.heights.cols()) ==
              layout.count);
        const double foot =
            0.5 * spec.diameter_mm - spec.rim.width_mm -
            spec.rim.height_mm * std::tan(spec.rim.draft_deg * std::numbers::pi / 180);
        CHECK(face.bead_radius_mm + 0.3 < foot);
    }
}

TEST_CASE("the rim's inner wall has its draft angle")
{
    for (const double draft : {0.0, 10.0, 30.0}) {
        CoinSpec spec;
        spec.diameter_mm = 30;
        spec.pixel_mm = 0.02;
        spec.field_mm = 0.25;
        spec.rim = {2.0, 0.6, draft};
        const CoinFace face = compose_coin(spec, {}, "test");
        const double r_top = 15 - 2.0, wall = 0.6 * std::tan(draft * std::numbers::pi / 180);
        const HeightField& h = face.heights;
        int checked = 0;
        for (int r = 0; r < h.rows(); ++r)
            for (int c = 0; c < h.cols(); ++c) {
                if (!h.foreground(r, c))
                    continue;
                const double rad = radius_of(h, r, c);
                const double above = h.at(r, c) - 0.25;
                if (rad > r_top + 0.02)
                    CHECK(above == Approx(0.6).margin(1e-5)); // flat top to the edge
                else if (rad < r_top - wall - 0.02)
                    CHECK(above == Approx(0.0).margin(1e-6)); // field
                else if (draft > 0 && rad < r_top - 0.02 && rad > r_top - wall + 0.02) {
                    // on the wall: height falls 1/tan(draft) per mm inwards
                    CHECK(above ==
                          Approx(0.6 - (r_top - rad) / std::tan(draft * std::numbers::pi / 180))
                              .margin(1e-3));
                    ++checked;
                }
            }
        if (draft > 0)
            CHECK(checked > 100);
    }
}

TEST_CASE(
    "composition: raised letters over the field and portrait by max, incuse cut into the field")
{
    CoinSpec spec;
    spec.diameter_mm = 30;
    spec.pixel_mm = 0.04;
    spec.field_mm = 0.5;
    spec.rim = {1.0, 0.4, 15};
    spec.portrait = {16.0, 0.8};
    LegendSpec raised;
    raised.text = "OVER";
    raised.layout = LegendLayout::straight;
    raised.cap_height_mm = 3;
    raised.letter_height_mm = 0.3;
    raised.draft_deg = 0;
    raised.y_mm = 6.5; // its feet over the dome's edge
    LegendSpec incuse = raised;
    incuse.text = "CUT";
    incuse.y_mm = -11;
    incuse.incuse = true;
    spec.legends = {raised, incuse};
    const HeightField portrait = dome();
    const CoinFace with = compose_coin(spec, portrait, "test");
    spec.legends.clear();
    const CoinFace without = compose_coin(spec, portrait, "test");
    const HeightField& a = with.heights;
    int over = 0, cut = 0, on_dome = 0;
    for (int r = 0; r < a.rows(); ++r)
        for (int c = 0; c < a.cols(); ++c) {
            const std::size_t k = a.index(r, c);
            if (!a.foreground(r, c))
                continue;
            const float base = without.heights.at(r, c);
            CHECK(base >= 0.5f - 1e-6f);
            if (!with.masks.lettering[k]) {
                CHECK(a.at(r, c) == base);
                continue;
            }
            const float h = a.at(r, c);
            if (a.y_of(r) - 15 > -5) { // the raised word, over the portrait's dome
                CHECK(h >= base - 1e-6f);
                CHECK(h <= std::max(base, 0.5f + 0.3f) + 1e-6f);
                over += std::abs(h - 0.8f) < 1e-5f && base < 0.8f;
                on_dome += h > 0.8f + 1e-4f && h == base;
            } else { // the incuse word, cut below the field
                CHECK(h < 0.5f);
                CHECK(h >= 0.5f - 0.3f - 1e-6f);
                cut += std::abs(h - 0.2f) < 1e-5f;
            }
        }
    CHECK(over > 500);
    CHECK(on_dome > 10); // where the dome stands higher than the letter, the dome
    CHECK(cut > 500);
    // the portrait's highest point is depth above the field, inside its circle
    CHECK(without.heights.foreground_range().max == Approx(0.5 + 0.8).margin(0.01));
}

TEST_CASE("coin errors name their key")
{
    CoinSpec spec;
    spec.rim.width_mm = -1;
    CHECK(test::error_location([&] { compose_coin(spec, {}, "job.toml"); }) == "coin.rim.width_mm");
    spec = {};
    spec.beads.diameter_mm = 0.5;
    CHECK(test::error_location([&] { compose_coin(spec, {}, "job.toml"); }) == "coin.beads.count");
    spec = {};
    spec.portrait.diameter_mm = 20;
    CHECK(test::error_source([&] { compose_coin(spec, {}, "job.toml"); }) == "job.toml");
    spec = {};
    LegendSpec l;
    l.text = "X";
    l.radius_mm = 10;
    l.font = "No Such Family Basso";
    spec.legends = {l};
    try {
        compose_coin(spec, {}, "job.toml");
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.source() == "job.toml");
        CHECK(e.location() == "coin.legend[1].font");
    }
}
