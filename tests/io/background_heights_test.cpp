// Surfaces defined on every cell (the CL surface): background heights kept
// through EXR (mask in A) and PFM.
#include "basso/io/depth_image.hpp"
#include "basso/io/exr.hpp"
#include "basso/io/pfm.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace basso;

namespace {
/// 6 x 5 cells, background on the border, every height distinct and non-zero.
HeightField bordered()
{
    HeightField field(6, 5, 0.5);
    field.set_pixel_known(true);
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 5; ++c) {
            field.at(r, c) = 0.25f + 1.5f * float(r) - 0.75f * float(c);
            field.set_foreground(r, c, r > 0 && r < 5 && c > 0 && c < 4);
        }
    return field;
}
} // namespace

TEST_CASE("EXR with kept background heights: Y holds every cell, A the mask", "[io][exr]")
{
    test::TempDir dir;
    HeightField field = bordered();
    field.at(0, 0) = std::numeric_limits<float>::quiet_NaN(); // written as 0
    io::write_exr(dir / "k.exr", field, io::BackgroundHeights::kept);
    const HeightField kept = io::read_exr(dir / "k.exr", std::nullopt, io::BackgroundHeights::kept);
    CHECK(kept.mask() == field.mask());
    CHECK(kept.at(0, 0) == 0.0f);
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 5; ++c)
            if (r + c > 0)
                CHECK(kept.at(r, c) == field.at(r, c));
    // Read as a relief, the background is 0 as always.
    const HeightField relief = io::read_exr(dir / "k.exr");
    CHECK(relief.mask() == field.mask());
    CHECK(relief.at(0, 3) == 0.0f);
    CHECK(relief.at(2, 2) == field.at(2, 2));
    // The default writer still zeroes the background.
    io::write_exr(dir / "z.exr", field);
    const HeightField zeroed =
        io::read_exr(dir / "z.exr", std::nullopt, io::BackgroundHeights::kept);
    CHECK(zeroed.at(0, 3) == 0.0f);
    CHECK(zeroed.mask() == field.mask());
}

TEST_CASE("write_surface writes every cell's height to EXR and PFM", "[io]")
{
    test::TempDir dir;
    const HeightField field = bordered();
    io::write_surface(dir / "s.exr", field);
    io::write_surface(dir / "s.pfm", field);
    const HeightField exr = io::read_exr(dir / "s.exr", std::nullopt, io::BackgroundHeights::kept);
    const HeightField pfm = io::read_pfm(dir / "s.pfm");
    CHECK(exr.heights() == field.heights());
    CHECK(exr.mask() == field.mask());
    CHECK(pfm.heights() == field.heights());
    CHECK(pfm.foreground_count() == pfm.size()); // no NaN: nothing is background
    CHECK(dir.listing() == "s.exr\ns.pfm\n");
}
