// The tool-aware relief (design/tool_aware.hpp): machinable by its tool, the
// ordinary relief again for a tool that fits everywhere, and on a real model
// it keeps the detail that the ordinary relief's cut loses.
#include "basso/design/tool_aware.hpp"

#include "basso/core/error.hpp"
#include "basso/io/mesh.hpp"
#include "basso/io/rasterize.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/relief/detail.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

using namespace basso;

namespace {

/// A seeded random source: a dome in a disc with bumps and narrow grooves of
/// random place, width and depth (mm; 0.1 mm cells, 64 mm across).
HeightField random_source(std::uint32_t seed)
{
    const int n = 640;
    HeightField f(n, n, 0.1, 0.0f);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    struct Feature {
        double x, y, width, depth;
    };
    std::vector<Feature> features(40);
    for (Feature& g : features)
        g = {u(rng) * n, u(rng) * n, 2 + 20 * u(rng), (u(rng) - 0.6) * 8};
    const double c = n / 2.0, radius = 0.45 * n;
    for (int r = 0; r < n; ++r)
        for (int col = 0; col < n; ++col) {
            const double dx = (col - c) / radius, dy = (r - c) / radius, d2 = dx * dx + dy * dy;
            if (d2 >= 1.0) {
                f.set_foreground(r, col, false);
                continue;
            }
            double h = 60.0 * std::sqrt(1.0 - d2);
            for (const Feature& g : features) {
                const double e =
                    ((col - g.x) * (col - g.x) + (r - g.y) * (r - g.y)) / (g.width * g.width);
                h += g.depth * std::exp(-e);
            }
            h += 0.8 * std::sin(0.9 * col) * std::sin(0.7 * r);
            f.at(r, col) = static_cast<float>(h);
        }
    return f;
}

/// Fraction of the foreground where the tool's opening stands more than
/// `tol` above `relief`.
double unmachinable(const HeightField& relief, const tool::Cutter& cutter, double tol)
{
    const HeightField opened = morph::opening(relief, cutter);
    long fg = 0, off = 0;
    for (std::size_t k = 0; k < relief.size(); ++k)
        if (relief.mask()[k]) {
            ++fg;
            off += opened.heights()[k] - relief.heights()[k] > tol;
        }
    return double(off) / double(fg);
}

relief::ReliefParams four_mm()
{
    relief::ReliefParams p;
    p.depth_mm = 4.0;
    return p;
}

} // namespace

TEST_CASE("tool-aware relief: its tool can cut it, on random sources and every tool shape",
          "[design]")
{
    const char* specs[] = {"ball:3.175", "ball:1",       "bull:3.175:0.5",
                           "vbit:6:60",  "taper:0.5:10", "flat:2"};
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        const HeightField source = random_source(seed);
        for (const char* spec : specs) {
            const tool::Cutter cutter = tool::parse_cutter_spec(spec, "test");
            design::ToolAwareStats stats;
            const HeightField out =
                design::tool_aware_relief(source, four_mm(), cutter, {}, {}, &stats);
            INFO("seed " << seed << ", " << spec << ": the ordinary relief's cut misses "
                         << stats.unfollowed_before << " of the foreground");
            if (std::string(spec) == "ball:3.175") // the ordinary relief is not machinable
                CHECK(stats.unfollowed_before > 0.05);
            CHECK(unmachinable(out, cutter, 0.01) <= 0.01);
            CHECK(out.foreground_range().max == Approx(4.0).margin(1e-3)); // the depth asked
            CHECK(out.foreground_range().min >= 0.0f);
            for (std::size_t k = 0; k < out.size(); ++k)
                if (!out.mask()[k])
                    REQUIRE(out.heights()[k] == 0.0f);
        }
    }
}

TEST_CASE("tool-aware relief: a tool that fits everywhere gives the ordinary relief", "[design]")
{
    const HeightField source = random_source(7);
    const HeightField ordinary = relief::compress(source, four_mm());
    design::ToolAwareStats stats;
    const HeightField out = design::tool_aware_relief(
        source, four_mm(), tool::parse_cutter_spec("ball:0.01", "test"), {}, {}, &stats);
    CHECK(stats.unfollowed_before == 0.0);
    CHECK(stats.boost == 1.0);
    REQUIRE(out.size() == ordinary.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < out.size(); ++k)
        worst = std::max(worst, double(std::fabs(out.heights()[k] - ordinary.heights()[k])));
    CHECK(worst <= 1e-4);
}

TEST_CASE("tool-aware relief: the armadillo's cut keeps its detail (80 mm, 4 mm, ball 3.175)",
          "[design][model]")
{
    io::RasterOptions raster;
    raster.width_px = 640;
    raster.margin_px = 4;
    HeightField source =
        io::rasterize(io::read_mesh(test::cgal_data_path("armadillo.off")), raster);
    source.set_pixel(80.0 / 640);
    const tool::Cutter ball = tool::parse_cutter_spec("ball:3.175", "test");
    const HeightField ordinary = relief::compress(source, four_mm());
    const relief::DetailMeasure virtual_ordinary = relief::measure_detail(ordinary, source);
    const relief::DetailMeasure cut_ordinary =
        relief::measure_detail(morph::opening(ordinary, ball), source);
    const HeightField aware = design::tool_aware_relief(source, four_mm(), ball);
    const relief::DetailMeasure cut_aware =
        relief::measure_detail(morph::opening(aware, ball), source);
    INFO("ordinary: virtual " << virtual_ordinary.shade_gain << " / "
                              << virtual_ordinary.shade_fidelity << ", cut "
                              << cut_ordinary.shade_gain << " / " << cut_ordinary.shade_fidelity
                              << "; tool-aware cut " << cut_aware.shade_gain << " / "
                              << cut_aware.shade_fidelity);
    // The targets: >= 95 % of the virtual shade gain, fidelity within 0.03.
    CHECK(cut_aware.shade_gain >= 0.95 * virtual_ordinary.shade_gain);
    CHECK(cut_aware.shade_fidelity >= virtual_ordinary.shade_fidelity - 0.03);
    // And the ordinary relief's cut does not (what the test is about).
    CHECK(cut_ordinary.shade_fidelity < virtual_ordinary.shade_fidelity - 0.03);
}

TEST_CASE("tool-aware relief: bad options name the setting", "[design]")
{
    const HeightField source = random_source(1);
    const tool::Cutter ball = tool::parse_cutter_spec("ball:3.175", "test");
    design::ToolAwareOptions o;
    o.tolerance_mm = 0;
    CHECK(test::error_source([&] { design::tool_aware_relief(source, four_mm(), ball, o); }) ==
          "tolerance");
    o = {};
    o.damping = 1.5;
    CHECK_THROWS_AS(design::tool_aware_relief(source, four_mm(), ball, o), InputError);
}
