// ContactProfile::hessian_bound, the convexity gap the faces' row tables
// rely on (toolpath grid_faces.cpp): on random triangles within an annulus,
// sum l_i t(|v_i|) - t(|s|) never exceeds bound / 2 * sum l_i |v_i - s|^2.
#include "basso/morph/contact_profile.hpp"
#include "test_cutters.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace basso;

TEST_CASE("hessian bound: the profile's convexity gap over a triangle stays under it")
{
    const tool::Cutter cutter = GENERATE(from_range(test::cutters_of_radius(1.5)));
    const double margin = GENERATE(0.0, 0.001, 0.2);
    const morph::ContactProfile prof(cutter, margin);
    INFO(cutter.describe() << " margin " << margin);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double R = prof.radius();
    int finite = 0;
    for (int k = 0; k < 4000; ++k) {
        // A small triangle (legs up to 0.3 mm) somewhere within reach.
        const double leg = 0.3 * u(rng);
        const double cx = (2.0 * u(rng) - 1.0) * R, cy = (2.0 * u(rng) - 1.0) * R;
        const double vx[3] = {cx, cx + leg, cx}, vy[3] = {cy, cy, cy + leg};
        double lo = 1e300, hi = 0.0;
        for (int i = 0; i < 3; ++i)
            hi = std::max(hi, std::hypot(vx[i], vy[i]));
        if (hi > R)
            continue;
        // The distance range of the triangle's points: its vertices' largest,
        // and the nearest point (sampled finely plus the vertices: a lower
        // bound is what the bound needs, so take a little less).
        for (int a = 0; a <= 40; ++a)
            for (int b = 0; a + b <= 40; ++b) {
                const double l1 = a / 40.0, l2 = b / 40.0;
                lo = std::min(lo, std::hypot(cx + l1 * leg, cy + l2 * leg));
            }
        lo = std::max(0.0, lo - leg / 20.0);
        const double L = prof.hessian_bound(lo, hi);
        REQUIRE(L >= 0.0);
        if (!std::isfinite(L))
            continue;
        ++finite;
        for (int q = 0; q < 30; ++q) {
            double l[3] = {u(rng), u(rng), u(rng)};
            const double sum = l[0] + l[1] + l[2];
            for (double& x : l)
                x /= sum;
            const double sx = l[0] * vx[0] + l[1] * vx[1] + l[2] * vx[2];
            const double sy = l[0] * vy[0] + l[1] * vy[1] + l[2] * vy[2];
            double gap = -prof.t(std::hypot(sx, sy)), spread = 0.0;
            for (int i = 0; i < 3; ++i) {
                gap += l[i] * prof.t(std::hypot(vx[i], vy[i]));
                spread += l[i] * ((vx[i] - sx) * (vx[i] - sx) + (vy[i] - sy) * (vy[i] - sy));
            }
            INFO("triangle at " << cx << ", " << cy << " leg " << leg << " L " << L);
            REQUIRE(gap <= 0.5 * L * spread + 1e-12);
        }
    }
    CHECK(finite > 100);
}

TEST_CASE("hessian bound: infinite across a kink or beyond the reach")
{
    const morph::ContactProfile sharp(tool::Cutter::vbit(3.0, 60.0));
    CHECK(std::isinf(sharp.hessian_bound(0.0, 0.5)));
    CHECK(std::isfinite(sharp.hessian_bound(0.1, 0.5)));
    const morph::ContactProfile tipped(tool::Cutter::vbit(3.0, 90.0, 0.6));
    CHECK(tipped.hessian_bound(0.0, 0.29) == 0.0);
    CHECK(std::isinf(tipped.hessian_bound(0.2, 0.4)));
    const morph::ContactProfile ball(tool::Cutter::ball(3.0));
    CHECK(std::isinf(ball.hessian_bound(0.0, 1.5)));
    CHECK(std::isinf(ball.hessian_bound(0.0, 1.6)));
    CHECK(ball.hessian_bound(0.0, 0.0) == Approx(1.0 / 1.5));
    CHECK(morph::ContactProfile(tool::Cutter::flat(3.0)).hessian_bound(0.0, 1.5) == 0.0);
}
