// The brute-force drop-cutter on the triangulated height field (the test
// oracle for "the surface between samples"): exact on planes, never below a
// dense sampling of the surface, and every answer attained by a surface point.
#include "basso/morph/brute_force.hpp"
#include "morph_fixtures.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace basso;

namespace {

/// The triangulated surface at machine XY, written independently of the
/// oracle: the block under the point, split along the diagonal whose ends
/// differ less (SW-NE on a tie). NaN outside the hull of the cell centres.
double h_lin(const HeightField& f, double x, double y)
{
    const double u = x / f.pixel() - 0.5, v = f.rows() - 0.5 - y / f.pixel();
    const double eps = 1e-9;
    if (u < -eps || v < -eps || u > f.cols() - 1 + eps || v > f.rows() - 1 + eps)
        return std::nan("");
    const int c = std::clamp(static_cast<int>(std::floor(u)), 0, f.cols() - 2);
    const int r = std::clamp(static_cast<int>(std::floor(v)), 0, f.rows() - 2);
    const double fu = std::clamp(u - c, 0.0, 1.0), fv = std::clamp(v - r, 0.0, 1.0);
    const double nw = f.at(r, c), ne = f.at(r, c + 1), sw = f.at(r + 1, c), se = f.at(r + 1, c + 1);
    if (std::abs(sw - ne) <= std::abs(nw - se))
        return fu + fv <= 1.0 ? nw + fu * (ne - nw) + fv * (sw - nw)
                              : se + (1.0 - fu) * (sw - se) + (1.0 - fv) * (ne - se);
    return fv >= fu ? sw + fu * (se - sw) + (1.0 - fv) * (nw - sw)
                    : ne + (1.0 - fu) * (nw - ne) + fv * (se - ne);
}

/// max over a dense sampling of the surface within R of p (a grid of
/// pixel / 16, the rim at 2000 angles, every cell centre): <= CL_tri.
double sampled_drop(const HeightField& f, const tool::Cutter& cutter, double x, double y)
{
    const double R = cutter.radius(), step = f.pixel() / 16.0;
    double best = -std::numeric_limits<double>::infinity();
    const auto offer = [&](double sx, double sy) {
        const double d = std::hypot(sx - x, sy - y);
        const double h = h_lin(f, sx, sy);
        if (d <= R && std::isfinite(h))
            best = std::max(best, h - cutter.height_at(d));
    };
    for (double dy = -R; dy <= R; dy += step)
        for (double dx = -R; dx <= R; dx += step)
            offer(x + dx, y + dy);
    for (int k = 0; k < 2000; ++k) {
        const double a = 2.0 * M_PI * k / 2000.0;
        offer(x + R * (1.0 - 1e-12) * std::cos(a), y + R * (1.0 - 1e-12) * std::sin(a));
    }
    for (int r = 0; r < f.rows(); ++r)
        for (int c = 0; c < f.cols(); ++c)
            offer(f.x_of(c), f.y_of(r));
    return best;
}

/// A small relief with a sharp step (a raised block) and background cells.
HeightField stepped_relief(std::mt19937& rng, int rows, int cols, double pixel)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    HeightField f(rows, cols, pixel);
    const int r0 = 2 + static_cast<int>(u(rng) * 4), c0 = 2 + static_cast<int>(u(rng) * 4);
    const double step = 0.5 + 2.0 * u(rng);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            double h = 0.3 * std::sin(0.7 * r + 3.0 * u(rng)) + 0.1 * u(rng) + 0.5;
            if (r >= r0 && r < r0 + 5 && c >= c0 && c < c0 + 6)
                h += step;
            const bool background = r == 0 || c == cols - 1 || u(rng) < 0.05;
            f.set_foreground(r, c, !background);
            f.at(r, c) = background ? 0.0f : static_cast<float>(h);
        }
    return f;
}

} // namespace

TEST_CASE("triangle drop-cutter on a plane: h(p) + max over rho of |g| rho - t(rho)", "[morph]")
{
    // Heights exact in float: the triangulated surface is the plane itself.
    const double px = 0.125, gx = 0.25, gy = 0.125;
    HeightField f(41, 41, px);
    for (int r = 0; r < 41; ++r)
        for (int c = 0; c < 41; ++c)
            f.at(r, c) = static_cast<float>(1.0 + gx * f.x_of(c) + gy * f.y_of(r));
    const double x = f.x_of(20) + 0.03, y = f.y_of(20) - 0.051;
    const double h = 1.0 + gx * x + gy * y, g = std::hypot(gx, gy);
    for (const tool::Cutter& cutter : test::cutters_of_radius(1.5)) {
        INFO(cutter.describe());
        const morph::SurfaceContact got = morph::brute_force_triangle_drop(f, cutter, x, y);
        double expected = -1e30; // max over rho of g rho - t(rho), sampled finely
        for (int k = 0; k <= 200000; ++k) {
            const double rho = 1.5 * k / 200000.0;
            expected = std::max(expected, g * rho - cutter.height_at(rho));
        }
        CHECK(got.z - h >= expected - 1e-12);
        CHECK(got.z - h <= expected + 1e-6);
        CHECK(got.h == Approx(1.0 + gx * got.x + gy * got.y).margin(1e-12));
    }
    const double R = 1.5;
    CHECK(morph::brute_force_triangle_drop(f, tool::Cutter::flat(2 * R), x, y).z ==
          Approx(h + g * R).margin(1e-9));
    CHECK(morph::brute_force_triangle_drop(f, tool::Cutter::ball(2 * R), x, y).z ==
          Approx(h + R * (std::sqrt(1.0 + g * g) - 1.0)).margin(1e-9));
    // A cone steeper than the plane touches with its tip.
    CHECK(morph::brute_force_triangle_drop(f, tool::Cutter::vbit(2 * R, 90.0), x, y).z ==
          Approx(h).margin(1e-9));
}

TEST_CASE("triangle drop-cutter vs dense sampling on stepped reliefs, every cutter", "[morph]")
{
    std::mt19937 rng(20261217);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 3; ++trial) {
        const HeightField f = stepped_relief(rng, 13, 15, 0.2);
        for (const tool::Cutter& cutter : test::cutters_of_radius(0.45 + 0.4 * trial)) {
            INFO("trial " << trial << ", " << cutter.describe());
            const HeightField points = morph::brute_force_cl_surface(f, cutter);
            const HeightField tri = morph::brute_force_triangle_cl(f, cutter);
            for (int r = 0; r < f.rows(); ++r)
                for (int c = 0; c < f.cols(); ++c)
                    CHECK(tri.at(r, c) >=
                          points.at(r, c) - 1e-5f); // the vertices are surface points
            for (int q = 0; q < 25; ++q) {
                const double x = u(rng) * f.width_mm(), y = u(rng) * f.height_mm();
                INFO("at " << x << " " << y);
                const morph::SurfaceContact got = morph::brute_force_triangle_drop(f, cutter, x, y);
                const double sampled = sampled_drop(f, cutter, x, y);
                CHECK(got.z >= sampled - 1e-9);
                // Attained: the contact is a surface point within reach.
                const double d = std::hypot(got.x - x, got.y - y);
                CHECK(d <= cutter.radius() * (1.0 + 1e-9));
                CHECK(got.h == Approx(h_lin(f, got.x, got.y)).margin(1e-9));
                CHECK(got.z ==
                      Approx(got.h - cutter.height_at(std::min(d, cutter.radius()))).margin(1e-9));
            }
            // At the cell centres the batch agrees with the single queries.
            for (int k = 0; k < 5; ++k) {
                const int r = static_cast<int>(u(rng) * f.rows()),
                          c = static_cast<int>(u(rng) * f.cols());
                CHECK(tri.at(r, c) ==
                      static_cast<float>(
                          morph::brute_force_triangle_drop(f, cutter, f.x_of(c), f.y_of(r)).z));
            }
        }
    }
}
