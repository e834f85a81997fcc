// The row transform has three codes: the envelopes (scalar, and SIMD with
// Highway, one row kernel per lane: 8 on AVX2, 16 on AVX-512, for each
// target the processor has) and the direct transform (2w + 1 taps a cell,
// scalar and SIMD), which by default takes every kernel up to 100 cells
// wide. cl_surface_test.cpp runs whichever this machine picks; here each is
// forced in its own test case (the SIMD ones, tagged [simd], run every
// target this processor has and warn about the others) and checked against
// brute force and, bit for bit, SIMD against scalar, on the cases where they
// differ most: many row kernels (large R), pruned blocks (a dome on a
// floor), rough fields (many crossings corrected by search), NaN-free
// background holes.
#include "basso/morph/brute_force.hpp"
#include "basso/morph/cl_surface.hpp"

#include "morph_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using basso::HeightField;
using basso::tool::Cutter;
namespace morph = basso::morph;
using basso::test::DirectLimit;
using basso::test::max_difference;

namespace {

/// Rough noise, a wall, holes in the mask and a raised plateau.
HeightField test_field(int rows, int cols, double pixel, std::uint32_t seed)
{
    HeightField field = basso::test::random_field(rows, cols, pixel, 0.0f, 0.4f, seed);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            float& h = field.at(r, c);
            h += static_cast<float>(0.8 * std::sin(0.21 * c) + (c > cols / 3 ? 1.0 : 0.0));
            if (r > rows / 2 && c > cols / 2)
                h = 2.0f; // a plateau: ties everywhere
            if ((r * 5 + c * 3) % 13 == 0)
                field.set_foreground(r, c, false);
        }
    return field;
}

void check_against_brute_force()
{
    const double pixel = 0.1;
    for (double radius_px : {1.5, 4.0, 17.0, 40.0}) {
        const double d = 2.0 * radius_px * pixel;
        for (const Cutter& cutter :
             {Cutter::flat(d), Cutter::ball(d), Cutter::bull(d, 0.3 * d), Cutter::vbit(d, 90.0),
              Cutter::tapered_ball(0.4 * d, 15.0, d)}) {
            const HeightField field = test_field(40 + static_cast<int>(radius_px), 57, pixel,
                                                 static_cast<std::uint32_t>(radius_px * 10));
            INFO(cutter.spec() << " R=" << radius_px << " px");
            CHECK(max_difference(morph::cl_surface(field, cutter, 5),
                                 morph::brute_force_cl_surface(field, cutter, 5)) < 1e-5);
            CHECK(max_difference(morph::opening(field, cutter),
                                 morph::brute_force_opening(field, cutter)) < 1e-5);
        }
    }
}

} // namespace

TEST_CASE("scalar envelopes match brute force", "[cl_surface][envelope]")
{
    const DirectLimit envelopes(DirectLimit::envelopes_only);
    basso::test::on_scalar_envelopes(check_against_brute_force);
}

TEST_CASE("SIMD envelopes match brute force, every target", "[cl_surface][envelope][simd]")
{
    const DirectLimit envelopes(DirectLimit::envelopes_only);
    basso::test::on_simd_envelopes(check_against_brute_force);
}

TEST_CASE("scalar direct transforms match brute force", "[cl_surface][direct]")
{
    const DirectLimit direct(DirectLimit::direct_only);
    basso::test::on_scalar_envelopes(check_against_brute_force);
}

TEST_CASE("SIMD direct transforms match brute force, every target", "[cl_surface][direct][simd]")
{
    const DirectLimit direct(DirectLimit::direct_only);
    basso::test::on_simd_envelopes(check_against_brute_force);
}

TEST_CASE("the default limit mixes direct and envelope kernels and matches brute force",
          "[cl_surface][direct]")
{
    // R = 104 cells: the kernels of |dy| < 29 are wider than 100 cells.
    const double pixel = 0.1;
    const HeightField field = test_field(150, 61, pixel, 104);
    for (const Cutter& cutter : {Cutter::ball(20.8), Cutter::vbit(20.8, 90.0)}) {
        INFO(cutter.spec());
        const morph::Machinable both = morph::machinable(field, cutter);
        CHECK(max_difference(both.cl, morph::brute_force_cl_surface(field, cutter)) < 1e-5);
        CHECK(max_difference(both.opened, morph::brute_force_opening(field, cutter)) < 1e-5);
    }
}

namespace {

/// The SIMD code of every target against the scalar code, bit for bit, with
/// kernels up to `direct_limit` cells wide computed directly.
void check_simd_against_scalar(int direct_limit)
{
    const DirectLimit limit(direct_limit);
    // Rough fields (many crossings near cell boundaries, corrected by search),
    // every shape, R up to 60 cells (several SIMD groups and a remainder).
    const double pixel = 0.1;
    struct Case {
        HeightField field;
        Cutter cutter;
        HeightField cl, opened, cl_margin;
    };
    std::vector<Case> cases;
    for (double radius_px : {3.0, 17.0, 40.0, 61.0})
        for (const Cutter& cutter : basso::test::cutters_of_radius(radius_px * pixel))
            cases.push_back({test_field(45 + static_cast<int>(radius_px), 71, pixel,
                                        static_cast<std::uint32_t>(radius_px * 7)),
                             cutter,
                             {},
                             {},
                             {}});
    basso::test::on_scalar_envelopes([&] {
        for (Case& c : cases) {
            const morph::Machinable both = morph::machinable(c.field, c.cutter);
            c.cl = both.cl;
            c.opened = both.opened;
            c.cl_margin = morph::cl_surface(c.field, c.cutter, 7);
        }
    });
    basso::test::on_simd_envelopes([&] {
        for (const Case& c : cases) {
            INFO(c.cutter.spec());
            const morph::Machinable both = morph::machinable(c.field, c.cutter);
            CHECK(max_difference(both.cl, c.cl) == 0.0);
            CHECK(max_difference(both.opened, c.opened) == 0.0);
            CHECK(max_difference(morph::cl_surface(c.field, c.cutter, 7), c.cl_margin) == 0.0);
        }
    });
}

} // namespace

TEST_CASE("SIMD envelopes give the scalar code's heights bit for bit, every target",
          "[cl_surface][envelope][simd]")
{
    check_simd_against_scalar(DirectLimit::envelopes_only);
}

TEST_CASE("SIMD direct transforms give the scalar code's heights bit for bit, every target",
          "[cl_surface][direct][simd]")
{
    check_simd_against_scalar(DirectLimit::direct_only);
}
