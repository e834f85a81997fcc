// The fast drop-cutter on the triangulated height field (cl_triangles.hpp)
// against the brute-force oracle (brute_force_triangle_cl) on small random
// reliefs with steps and background cells, every cutter shape.
#include "basso/morph/brute_force.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/morph/cl_triangles.hpp"
#include "morph_fixtures.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace basso;

namespace {

/// A small relief with sharp steps (a raised block, a pit), a sloped ramp
/// and background cells at 0 (one of them NaN).
HeightField stepped_relief(std::mt19937& rng, int rows, int cols, double pixel)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    HeightField f(rows, cols, pixel);
    const int r0 = static_cast<int>(u(rng) * rows * 0.6),
              c0 = static_cast<int>(u(rng) * cols * 0.6);
    const int r1 = static_cast<int>(u(rng) * rows), c1 = static_cast<int>(u(rng) * cols);
    const double step = 0.5 + 2.0 * u(rng), ramp = 2.0 * u(rng) - 1.0;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            double h =
                0.3 * std::sin(0.7 * r + 3.0 * u(rng)) + 0.1 * u(rng) + 0.5 + ramp * c * 0.05;
            if (r >= r0 && r < r0 + 4 && c >= c0 && c < c0 + 5)
                h += step;
            if (r == r1 || c == c1)
                h -= 0.4 * step;
            const bool background = u(rng) < 0.08;
            f.set_foreground(r, c, !background);
            f.at(r, c) = background ? (u(rng) < 0.2 ? std::nanf("") : 0.0f) : static_cast<float>(h);
        }
    return f;
}

/// CHECKs fast == oracle to 1e-6 mm and fast >= the point CL on every cell.
void compare(const HeightField& f, double radius)
{
    for (const tool::Cutter& cutter : test::cutters_of_radius(radius)) {
        INFO(f.rows() << " x " << f.cols() << ", pixel " << f.pixel() << ", " << cutter.describe());
        const HeightField fast = morph::cl_surface_triangles(f, cutter);
        const HeightField oracle = morph::brute_force_triangle_cl(f, cutter);
        const HeightField points = morph::cl_surface(f, cutter);
        REQUIRE(fast.rows() == f.rows());
        REQUIRE(fast.cols() == f.cols());
        CHECK(fast.pixel() == f.pixel());
        CHECK(fast.mask() == f.mask());
        double worst = 0.0, below = 0.0;
        for (std::size_t i = 0; i < f.size(); ++i) {
            const float a = fast.heights()[i], b = oracle.heights()[i];
            REQUIRE(std::isfinite(a));
            worst = std::max(worst, std::abs(double(a) - b));
            below = std::max(below, double(points.heights()[i]) - a);
        }
        CHECK(worst <= 1e-6);
        CHECK(below <= 0.0);
    }
}

} // namespace

TEST_CASE("triangle CL surface equals the brute-force oracle on stepped reliefs, every cutter",
          "[morph]")
{
    std::mt19937 rng(20261217);
    const int sizes[][2] = {{13, 15}, {9, 7}, {17, 21}};
    const double radii[] = {0.25, 0.45, 0.85, 1.3};
    for (int trial = 0; trial < 3; ++trial)
        for (double radius : radii) {
            const HeightField f = stepped_relief(rng, sizes[trial][0], sizes[trial][1], 0.2);
            compare(f, radius);
        }
    // Another pixel size, a radius smaller than a cell.
    compare(stepped_relief(rng, 11, 12, 0.5), 0.3);
    compare(stepped_relief(rng, 11, 12, 0.05), 0.33);
}

TEST_CASE("triangle CL surface of a single row or column: segments only", "[morph]")
{
    std::mt19937 rng(7);
    compare(stepped_relief(rng, 1, 19, 0.2), 0.85);
    compare(stepped_relief(rng, 23, 1, 0.2), 0.85);
    compare(stepped_relief(rng, 1, 1, 0.2), 0.85);
    compare(stepped_relief(rng, 2, 2, 0.2), 0.85);
}

TEST_CASE("triangle CL surface on a plane: h + max over rho of |g| rho - t(rho)", "[morph]")
{
    const double px = 0.125, gx = 0.25, gy = 0.125, g = std::hypot(gx, gy);
    HeightField f(31, 31, px);
    for (int r = 0; r < 31; ++r)
        for (int c = 0; c < 31; ++c)
            f.at(r, c) = static_cast<float>(1.0 + gx * f.x_of(c) + gy * f.y_of(r));
    const double R = 1.0;
    const HeightField flat = morph::cl_surface_triangles(f, tool::Cutter::flat(2 * R));
    const HeightField ball = morph::cl_surface_triangles(f, tool::Cutter::ball(2 * R));
    // Far enough from the edges that the whole disk is on the plane.
    for (int r = 10; r < 21; ++r)
        for (int c = 10; c < 21; ++c) {
            const double h = f.at(r, c);
            CHECK(flat.at(r, c) == Approx(h + g * R).margin(1e-5));
            CHECK(ball.at(r, c) == Approx(h + R * (std::sqrt(1.0 + g * g) - 1.0)).margin(1e-5));
        }
}
