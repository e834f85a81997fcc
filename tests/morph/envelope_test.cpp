// The envelope has two builds and two sweeps: scalar, and AVX-512 (16 row
// kernels per register) where the processor has it. cl_surface_test.cpp
// runs whichever this machine picks; here each is forced in its own test
// case (the AVX-512 one, tagged [avx512], is skipped with a warning on a
// processor without it) and checked against brute force, on the cases where they differ most: many
// row kernels (large R), pruned blocks (a dome on a floor), rough fields (many crossings corrected
// by search), NaN-free background holes.
#include "basso/morph/brute_force.hpp"
#include "basso/morph/cl_surface.hpp"

#include "morph_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using basso::HeightField;
using basso::tool::Cutter;
namespace morph = basso::morph;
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
    basso::test::on_scalar_envelopes(check_against_brute_force);
}

TEST_CASE("AVX-512 envelopes match brute force", "[cl_surface][envelope][avx512]")
{
    basso::test::on_avx512_envelopes(check_against_brute_force);
}
