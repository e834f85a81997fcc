// The relief of a real model: the armadillo from CGAL's data, seen from +z.
#include "basso/io/mesh.hpp"
#include "basso/io/rasterize.hpp"
#include "basso/relief/compress.hpp"
#include "relief_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

using namespace basso;

TEST_CASE("armadillo at ratio 0.02: far more fine detail than linear rescaling", "[relief][model]")
{
    io::RasterOptions raster;
    raster.width_px = 640; // the thesis' scale
    raster.margin_px = 4;
    const HeightField in =
        io::rasterize(io::read_mesh(test::cgal_data_path("armadillo.off")), raster);
    relief::ReliefParams params;
    params.ratio = 0.02;
    relief::ReliefStats stats;
    const HeightField relief = relief::compress(in, params, {}, &stats);
    params.method = relief::Method::linear;
    const HeightField linear = relief::compress(in, params);

    CHECK(stats.achieved_ratio == Approx(0.02).epsilon(1e-3));
    CHECK(relief.foreground_range().span() / in.foreground_range().span() ==
          Approx(0.02).epsilon(1e-3));
    CHECK(relief.foreground_range().min == 0.0f);
    // Band-pass 2..8 px at 640 px: armour plates, muscles, claws.
    const double gradient = test::relief::band_rms(relief, 2, 8);
    const double flat = test::relief::band_rms(linear, 2, 8);
    INFO("band-pass detail: gradient " << gradient << ", linear " << flat << ", tau " << stats.tau
                                       << ", " << stats.solver_iterations << " solver iterations");
    CHECK(gradient >= 3.0 * flat);
    for (std::size_t k = 0; k < relief.size(); ++k)
        if (!relief.mask()[k])
            REQUIRE(relief.heights()[k] == 0.0f);
}
