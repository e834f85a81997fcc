// DropCutter on the triangulated surface against the morph module's
// brute-force drop-cutter on triangles (golden-section searches per face),
// at random XY, for every cutter shape.
#include "triangle_fixtures.hpp"

#include "basso/morph/brute_force.hpp"
#include "basso/morph/cl_triangles.hpp"
#include "basso/toolpath/drop_cutter.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace basso;

TEST_CASE("triangle drop cutter equals the brute-force drop on triangles at random XY")
{
    std::mt19937 rng(1217);
    std::uniform_real_distribution<double> u(-0.1, 1.1);
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
        const HeightField f = test::faceted_relief(seed, 17 + static_cast<int>(seed), 19, 0.2);
        for (double radius : {0.13, 0.5, 1.1})
            for (const tool::Cutter& cutter : test::cutters_of_radius(radius)) {
                INFO("seed " << seed << ", " << cutter.describe());
                const toolpath::DropCutter drop(f, cutter, 0.0, toolpath::Surface::triangles);
                const toolpath::DropCutter points(f, cutter);
                for (int q = 0; q < 40; ++q) {
                    const double x = u(rng) * f.width_mm(), y = u(rng) * f.height_mm();
                    INFO("at " << x << " " << y);
                    const double expected = morph::brute_force_triangle_drop(f, cutter, x, y).z;
                    const double got = drop.at(x, y);
                    if (std::isinf(expected)) {
                        CHECK(got == expected);
                        continue;
                    }
                    CHECK(got == Approx(expected).margin(1e-6));
                    CHECK(got >= points.at(x, y) - 1e-12);
                }
            }
    }
}

TEST_CASE("triangle drop cutter at cell centres is the triangle CL surface")
{
    const HeightField f = test::faceted_relief(9, 21, 23, 0.15);
    for (const tool::Cutter& cutter : test::cutters_of_radius(0.7)) {
        INFO(cutter.describe());
        const HeightField cl = morph::cl_surface_triangles(f, cutter);
        const toolpath::DropCutter drop(f, cutter, 0.0, toolpath::Surface::triangles);
        for (int r = 0; r < f.rows(); ++r)
            for (int c = 0; c < f.cols(); ++c)
                REQUIRE(drop.at(f.x_of(c), f.y_of(r)) == Approx(cl.at(r, c)).margin(1e-5));
    }
}

TEST_CASE("triangle drop cutter with a rim margin covers every point within the margin")
{
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const HeightField f = test::faceted_relief(5, 19, 19, 0.2);
    const double margin = 0.05;
    for (const tool::Cutter& cutter : test::cutters_of_radius(0.6)) {
        INFO(cutter.describe());
        const toolpath::DropCutter drop(f, cutter, margin, toolpath::Surface::triangles);
        for (int q = 0; q < 30; ++q) {
            const double x = u(rng) * f.width_mm(), y = u(rng) * f.height_mm();
            const double z = drop.at(x, y);
            for (int k = 0; k < 8; ++k) {
                const double a = 0.785398 * k, d = margin * u(rng);
                const double near = morph::brute_force_triangle_drop(f, cutter, x + d * std::cos(a),
                                                                     y + d * std::sin(a))
                                        .z;
                CHECK(z >= near - 1e-9);
            }
        }
    }
}

TEST_CASE("triangle segment bound is above the triangle drop all along the segment")
{
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const HeightField f = test::faceted_relief(3, 18, 20, 0.2);
    for (const tool::Cutter& cutter : test::cutters_of_radius(0.55)) {
        INFO(cutter.describe());
        const toolpath::DropCutter drop(f, cutter, 0.0, toolpath::Surface::triangles);
        for (int q = 0; q < 12; ++q) {
            const double ax = u(rng) * f.width_mm(), ay = u(rng) * f.height_mm();
            const double bx = ax + (u(rng) - 0.5), by = ay + (u(rng) - 0.5);
            const double bound = drop.segment_bound(ax, ay, bx, by);
            for (int k = 0; k <= 100; ++k) {
                const double t = k / 100.0;
                CHECK(bound >= drop.at(ax + t * (bx - ax), ay + t * (by - ay)) - 1e-12);
            }
        }
    }
}
