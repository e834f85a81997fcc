// The detail measure (relief/detail.hpp) on surfaces whose answer is known:
// the source itself and any linear rescaling of it (gain 1, fidelity 1),
// unrelated noise (fidelity about 0), a blurred copy (less detail, still
// the same detail), and a copy with its fine detail boosted (more).
#include "basso/relief/detail.hpp"

#include "basso/core/error.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using basso::HeightField;
using basso::relief::measure_detail;

namespace {

/// A dome with ripples of two wavelengths inside a disc (the silhouette).
HeightField rippled_dome(int rows, int cols, double pixel)
{
    HeightField f(rows, cols, pixel, 0.0f);
    const double cx = cols / 2.0, cy = rows / 2.0, radius = 0.45 * std::min(rows, cols);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double dx = (c - cx) / radius, dy = (r - cy) / radius;
            const double d2 = dx * dx + dy * dy;
            if (d2 >= 1.0) {
                f.set_foreground(r, c, false);
                continue;
            }
            const double h = 20.0 * std::sqrt(1.0 - d2) +
                             0.6 * std::sin(0.35 * c) * std::cos(0.3 * r) +
                             0.25 * std::sin(1.3 * c + 0.9 * r);
            f.at(r, c) = static_cast<float>(h);
        }
    return f;
}

/// 3x3 box blur of the foreground, `passes` times.
HeightField blurred(HeightField f, int passes)
{
    for (int p = 0; p < passes; ++p) {
        const HeightField in = f;
        for (int r = 1; r + 1 < f.rows(); ++r)
            for (int c = 1; c + 1 < f.cols(); ++c) {
                if (!in.foreground(r, c))
                    continue;
                double sum = 0.0;
                int n = 0;
                for (int dr = -1; dr <= 1; ++dr)
                    for (int dc = -1; dc <= 1; ++dc)
                        if (in.foreground(r + dr, c + dc)) {
                            sum += in.at(r + dr, c + dc);
                            ++n;
                        }
                f.at(r, c) = static_cast<float>(sum / n);
            }
    }
    return f;
}

} // namespace

TEST_CASE("the source measured against itself: gain 1 exactly, fidelity 1", "[detail]")
{
    const HeightField source = rippled_dome(300, 320, 0.25);
    const auto m = measure_detail(source, source);
    REQUIRE(m.valid());
    CHECK(m.shade_gain == 1.0);
    CHECK(m.shade_fidelity == Approx(1.0).margin(1e-6));
    CHECK(m.scale == Approx(270.0 / 640.0).margin(0.005)); // the disc is 270 cells wide
}

TEST_CASE("a linear rescaling of the source: gain 1, fidelity 1", "[detail]")
{
    const HeightField source = rippled_dome(300, 320, 0.25);
    HeightField relief = source;
    for (float& h : relief.heights())
        h = 0.15f * h - 3.0f;
    const auto m = measure_detail(relief, source);
    CHECK(m.shade_gain == Approx(1.0).margin(1e-4));
    CHECK(m.shade_fidelity == Approx(1.0).margin(1e-4));
}

TEST_CASE("noise unrelated to the source has fidelity about 0", "[detail]")
{
    const HeightField source = rippled_dome(300, 320, 0.25);
    HeightField noise = basso::test::random_field(300, 320, 0.25, 0.0f, 2.0f, 17);
    noise.mask() = source.mask();
    const auto m = measure_detail(noise, source);
    REQUIRE(m.valid());
    CHECK(std::fabs(m.shade_fidelity) < 0.05);
}

TEST_CASE("blurring loses detail and boosting adds it, the detail staying the same", "[detail]")
{
    const HeightField source = rippled_dome(300, 320, 0.25);
    const HeightField soft = blurred(source, 2);
    const auto lost = measure_detail(soft, source);
    CHECK(lost.shade_gain < 0.8);
    CHECK(lost.shade_fidelity > 0.8);

    // source + 1.5 x (source - its blur): the fine detail 2.5 times as high.
    HeightField boosted = source;
    for (std::size_t i = 0; i < boosted.size(); ++i)
        boosted.heights()[i] += 1.5f * (source.heights()[i] - soft.heights()[i]);
    const auto gained = measure_detail(boosted, source);
    CHECK(gained.shade_gain > 1.3);
    CHECK(gained.shade_fidelity > 0.8);
}

TEST_CASE(
    "the detail measure: different grids throw, a silhouette thinner than the erosion has no cells",
    "[detail]")
{
    const HeightField source = rippled_dome(300, 320, 0.25);
    CHECK_THROWS_AS(measure_detail(HeightField(300, 321, 0.25), source), basso::InputError);
    CHECK_THROWS_AS(measure_detail(HeightField(300, 320, 0.2), source), basso::InputError);
    HeightField strip(300, 320, 0.25, 1.0f);
    for (int r = 0; r < 300; ++r)
        for (int c = 0; c < 320; ++c)
            strip.set_foreground(r, c, r >= 140 && r < 150);
    CHECK_FALSE(measure_detail(strip, strip).valid());
}
