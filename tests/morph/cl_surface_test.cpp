#include "basso/morph/cl_surface.hpp"

#include "basso/core/error.hpp"
#include "basso/morph/brute_force.hpp"

#include "morph_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using basso::HeightField;
using basso::tool::Cutter;
namespace morph = basso::morph;
using basso::test::cutters_of_radius;
using basso::test::max_difference;

namespace {

/// A field with smooth hills, a step and noise: walls, peaks and flats.
HeightField mixed_field(int rows, int cols, double pixel, std::uint32_t seed)
{
    HeightField field = basso::test::random_field(rows, cols, pixel, 0.0f, 0.3f, seed);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = c * pixel;
            const double y = r * pixel;
            float& h = field.at(r, c);
            h += static_cast<float>(2.0 * std::sin(0.3 * x) * std::cos(0.2 * y) +
                                    (c > cols / 2 ? 1.5 : 0.0));
            if ((r * 7 + c * 3) % 11 == 0)
                field.set_foreground(r, c, false);
        }
    return field;
}

/// A dome and a slot on a flat floor (background): mostly flat, so most
/// sources are pruned against the floor.
HeightField dome_on_floor(int rows, int cols, double pixel)
{
    HeightField field(rows, cols, pixel);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = (c - cols / 2.0) / cols, y = (r - rows / 2.0) / rows;
            const double d2 = 8.0 * (x * x + y * y);
            const bool inside = d2 < 1.0 && c != cols / 2;
            field.set_foreground(r, c, inside);
            field.at(r, c) = inside ? static_cast<float>(2.0 * std::sqrt(1.0 - d2)) : 0.0f;
        }
    return field;
}

} // namespace

TEST_CASE("CL surface and opening match brute force for every cutter", "[cl_surface]")
{
    const double pixel = 0.1;
    struct Case {
        int rows, cols;
        double radius_px;
    };
    for (const Case& k : {Case{17, 23, 1.0}, Case{31, 19, 2.5}, Case{29, 37, 5.0},
                          Case{45, 41, 12.3}, Case{33, 51, 30.0}, Case{27, 35, 80.0}}) {
        int index = 0;
        for (const Cutter& cutter : cutters_of_radius(k.radius_px * pixel)) {
            for (int pattern = 0; pattern < 3; ++pattern) {
                const std::uint32_t seed = 1000u * static_cast<std::uint32_t>(k.radius_px) + index;
                const HeightField field =
                    pattern == 0
                        ? basso::test::random_field(k.rows, k.cols, pixel, -2.0f, 3.0f, seed)
                    : pattern == 1 ? mixed_field(k.rows, k.cols, pixel, seed)
                                   : dome_on_floor(k.rows, k.cols, pixel);
                INFO(cutter.spec() << " on " << k.rows << "x" << k.cols << " R=" << k.radius_px
                                   << " px, pattern " << pattern);
                CHECK(max_difference(morph::cl_surface(field, cutter),
                                     morph::brute_force_cl_surface(field, cutter)) < 1e-5);
                CHECK(max_difference(morph::cl_surface(field, cutter, 7),
                                     morph::brute_force_cl_surface(field, cutter, 7)) < 1e-5);
                const morph::Machinable both = morph::machinable(field, cutter);
                CHECK(max_difference(both.opened, morph::brute_force_opening(field, cutter)) <
                      1e-5);
                CHECK(max_difference(both.cl, morph::cl_surface(field, cutter)) == 0.0);
                CHECK(both.opened.mask() == field.mask());
            }
            ++index;
        }
    }
}

TEST_CASE("the opening is above the input, idempotent, and exact where the tool fits",
          "[cl_surface]")
{
    const double pixel = 0.2;
    const HeightField field = mixed_field(61, 47, pixel, 7);
    for (const Cutter& cutter : cutters_of_radius(1.7)) {
        INFO(cutter.spec());
        const HeightField opened = morph::opening(field, cutter);
        bool above = true;
        for (std::size_t i = 0; i < field.size(); ++i)
            above = above && opened.heights()[i] >= field.heights()[i] - 1e-6f;
        CHECK(above);
        CHECK(max_difference(morph::opening(opened, cutter), opened) < 1e-5);
    }
}

TEST_CASE("a plane and a sphere bigger than the ball are left as they are", "[cl_surface]")
{
    const double pixel = 0.1;
    HeightField plane(41, 53, pixel);
    HeightField sphere(41, 53, pixel);
    const double big = 20.0; // mm, much larger than the 2 mm ball
    for (int r = 0; r < plane.rows(); ++r)
        for (int c = 0; c < plane.cols(); ++c) {
            const double x = plane.x_of(c) - 2.65;
            const double y = plane.y_of(r) - 2.05;
            plane.at(r, c) = static_cast<float>(0.3 * x - 0.2 * y + 1.0);
            sphere.at(r, c) = static_cast<float>(std::sqrt(big * big - x * x - y * y) - big);
        }
    const Cutter ball = Cutter::ball(4.0);
    CHECK(max_difference(morph::opening(plane, ball), plane) < 1e-5);
    CHECK(max_difference(morph::opening(sphere, ball), sphere) < 1e-5);
    CHECK(max_difference(morph::opening(plane, Cutter::tapered_ball(1.0, 10.0, 3.0)), plane) <
          1e-5);

    // A ball on a level plane: the tip sits on the plane everywhere.
    HeightField level(25, 31, pixel, 2.5f);
    CHECK(max_difference(morph::cl_surface(level, ball), level) == 0.0);
}

TEST_CASE("a flat cutter on a step, by hand", "[cl_surface]")
{
    // Columns 0..9 at 0 mm, 10..19 at 3 mm; pixel 1 mm; a flat end mill of
    // radius 2.5 mm reaches 2 cells either side.
    HeightField step(5, 20, 1.0);
    for (int r = 0; r < 5; ++r)
        for (int c = 10; c < 20; ++c)
            step.at(r, c) = 3.0f;
    const Cutter flat = Cutter::flat(5.0);
    const HeightField cl = morph::cl_surface(step, flat);
    for (int c = 0; c < 20; ++c)
        CHECK(cl.at(2, c) == (c >= 8 ? 3.0f : 0.0f));
    // The flat fits everywhere on a step whose lower side is wider than the tool.
    CHECK(max_difference(morph::opening(step, flat), step) == 0.0);

    // A slot 2 cells wide is too narrow for it: filled to the rim.
    HeightField slot(9, 20, 1.0, 3.0f);
    for (int r = 0; r < 9; ++r)
        slot.at(r, 9) = slot.at(r, 10) = 0.0f;
    const HeightField filled = morph::opening(slot, flat);
    CHECK(filled.at(4, 9) == 3.0f);
    CHECK(filled.at(4, 10) == 3.0f);
}

TEST_CASE("a V-bit in a V-groove, by hand", "[cl_surface]")
{
    // A 90 degree groove, walls at 45 degrees: h = |x| (pixel 0.5 mm). A
    // 90 degree V-bit fits exactly; a 60 degree bit too; a 120 degree one
    // stands on the walls: its tip stops at the depth where its cone touches.
    const double pixel = 0.5;
    HeightField groove(7, 41, pixel);
    for (int r = 0; r < groove.rows(); ++r)
        for (int c = 0; c < groove.cols(); ++c)
            groove.at(r, c) = static_cast<float>(std::abs(c - 20) * pixel);
    CHECK(max_difference(morph::opening(groove, Cutter::vbit(6.0, 90.0)), groove) < 1e-5);
    CHECK(max_difference(morph::opening(groove, Cutter::vbit(6.0, 60.0)), groove) < 1e-5);
    // 120 deg: t(r) = r / tan(60 deg). At the axis over the groove bottom,
    // CL = max_d |d| - |d| / tan 60 over the reach of 3 mm: at |d| = 3,
    // 3 - 3 / sqrt(3) = 1.2679 mm.
    const HeightField cl = morph::cl_surface(groove, Cutter::vbit(6.0, 120.0));
    CHECK(cl.at(3, 20) == Approx(3.0 - 3.0 / std::sqrt(3.0)).margin(1e-5));
    const HeightField opened = morph::opening(groove, Cutter::vbit(6.0, 120.0));
    CHECK(opened.at(3, 20) == Approx(3.0 - 3.0 / std::sqrt(3.0)).margin(1e-5));
}

TEST_CASE("bad inputs throw InputError", "[cl_surface]")
{
    HeightField field(5, 5, 0.1);
    field.at(2, 2) = NAN;
    CHECK_THROWS_AS(morph::cl_surface(field, Cutter::ball(1.0)), basso::InputError);
    field.set_foreground(2, 2, false); // a non-finite background is floor
    CHECK(morph::cl_surface(field, Cutter::flat(0.1)).at(2, 2) == 0.0f);
    CHECK_THROWS_AS(morph::cl_surface(field, Cutter::ball(1.0), -1), basso::InputError);
    CHECK_THROWS_AS(morph::opening(HeightField(), Cutter::ball(1.0)), basso::InputError);
}
