// The dilation runs row offset 0 first, then every 16th offset (seeds), then
// the rest, skipping blocks of sources that cannot raise the rows they reach
// and leaving the cells no remaining source can raise out of the write-out.
// Those shortcuts only act with R >= 16 cells and on fields where most
// sources lose (smooth hills under a fine texture, as real reliefs): here
// they are checked against brute force on such fields, with odd sizes and
// several R, for the scalar code and (in its own test case, tagged [simd])
// the SIMD code of every target the processor has.
#include "basso/morph/brute_force.hpp"
#include "basso/morph/cl_surface.hpp"

#include "morph_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using basso::HeightField;
using basso::tool::Cutter;
namespace morph = basso::morph;
using basso::test::cutters_of_radius;
using basso::test::DirectLimit;
using basso::test::max_difference;

namespace {

/// Smooth hills, steep walls and a texture finer than the tool (the
/// benchmark's relief on a small grid), plus `noise_mm` of per-cell noise.
HeightField textured_relief(int rows, int cols, double pixel, float noise_mm, std::uint32_t seed)
{
    HeightField field = basso::test::random_field(rows, cols, pixel, 0.0f, noise_mm, seed);
    const double two_pi = 6.283185307179586;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = c * pixel, y = r * pixel;
            double h = 1.5 * std::sin(0.9 * x + seed) * std::cos(0.7 * y) + 1.5;
            h += std::fmod(x + 0.5 * y, 4.0) < 1.3 ? 0.8 : 0.0;
            h += 0.02 * std::sin(two_pi * x / 0.8) * std::sin(two_pi * y / 0.8);
            field.at(r, c) += static_cast<float>(h);
        }
    return field;
}

/// The same with background holes whose stored height is NaN (floor 0).
HeightField with_nan_holes(HeightField field)
{
    for (int r = 0; r < field.rows(); ++r)
        for (int c = 0; c < field.cols(); ++c)
            if ((r / 5 + c / 7) % 6 == 0) {
                field.set_foreground(r, c, false);
                field.at(r, c) = std::numeric_limits<float>::quiet_NaN();
            }
    return field;
}

void check_pruned_against_brute_force()
{
    const double pixel = 0.1;
    struct Case {
        int rows, cols;
        double radius_px;
    };
    int index = 0;
    for (const Case& k :
         {Case{53, 71, 16.0}, Case{67, 45, 23.7}, Case{41, 59, 35.0}, Case{47, 63, 50.0}}) {
        const std::uint32_t seed = static_cast<std::uint32_t>(10 * k.radius_px);
        const HeightField fields[] = {
            textured_relief(k.rows, k.cols, pixel, 0.0f, seed),
            textured_relief(k.rows, k.cols, pixel, 0.05f, seed + 1),
            with_nan_holes(textured_relief(k.rows, k.cols, pixel, 0.0f, seed + 2))};
        const std::vector<Cutter> all = cutters_of_radius(k.radius_px * pixel);
        // The ball (the closed-form crossings) always, one other shape in turn.
        const Cutter other = all[index % 2 == 0 ? 0 : 2 + index % 4];
        ++index;
        for (const Cutter& cutter : {all[1], other}) {
            for (int f = 0; f < 3; ++f) {
                const HeightField& field = fields[f];
                INFO(cutter.spec() << " on " << k.rows << "x" << k.cols << " R=" << k.radius_px
                                   << " px, field " << f);
                CHECK(max_difference(morph::cl_surface(field, cutter),
                                     morph::brute_force_cl_surface(field, cutter)) < 1e-5);
                CHECK(max_difference(morph::cl_surface(field, cutter, 9),
                                     morph::brute_force_cl_surface(field, cutter, 9)) < 1e-5);
                const morph::Machinable both = morph::machinable(field, cutter);
                CHECK(max_difference(both.opened, morph::brute_force_opening(field, cutter)) <
                      1e-5);
                CHECK(max_difference(both.cl, morph::cl_surface(field, cutter)) == 0.0);
            }
        }
    }
}

} // namespace

TEST_CASE("seeded and pruned dilation matches brute force for large R (scalar)",
          "[cl_surface][pruning]")
{
    const DirectLimit envelopes(DirectLimit::envelopes_only);
    basso::test::on_scalar_envelopes(check_pruned_against_brute_force);
}

TEST_CASE("seeded and pruned dilation matches brute force for large R (SIMD, every target)",
          "[cl_surface][pruning][simd]")
{
    const DirectLimit envelopes(DirectLimit::envelopes_only);
    basso::test::on_simd_envelopes(check_pruned_against_brute_force);
}

TEST_CASE("pruned direct transforms match brute force for large R (scalar)",
          "[cl_surface][pruning][direct]")
{
    const DirectLimit direct(DirectLimit::direct_only);
    basso::test::on_scalar_envelopes(check_pruned_against_brute_force);
}

TEST_CASE("pruned direct transforms match brute force for large R (SIMD, every target)",
          "[cl_surface][pruning][direct][simd]")
{
    const DirectLimit direct(DirectLimit::direct_only);
    basso::test::on_simd_envelopes(check_pruned_against_brute_force);
}

TEST_CASE("a NaN background height is the same floor as a stored 0", "[cl_surface][pruning]")
{
    const HeightField holes = with_nan_holes(textured_relief(37, 43, 0.1, 0.05f, 3));
    HeightField zeros = holes;
    zeros.clear_background(0.0f);
    for (const Cutter& cutter : cutters_of_radius(1.7)) {
        INFO(cutter.spec());
        const morph::Machinable a = morph::machinable(holes, cutter);
        const morph::Machinable b = morph::machinable(zeros, cutter);
        CHECK(max_difference(a.cl, b.cl) == 0.0);
        CHECK(max_difference(a.opened, b.opened) == 0.0);
    }
}
