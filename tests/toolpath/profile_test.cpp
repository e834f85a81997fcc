// The drop-profile contract (toolpath/profile.hpp) on seeded random segments
// over a relief with hills, a ridge and a vertical step: the points run from
// a to b along the segment, each is the exact drop-cutter there (or, at a
// jump, a vertical move's corner on the lower side, above the drop-cutter),
// no two are further apart than the base step, and at every chord's midpoint
// the chord lies within [-below_mm, +above_mm] of the drop-cutter unless the
// bisection reached min_step_mm.
#include "basso/toolpath/profile.hpp"

#include "toolpath_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// at() or, with no cell within reach, the floor (the contract's rule).
double drop_z(const DropCutter& drop, double x, double y)
{
    const double z = drop.at(x, y);
    return std::isfinite(z) ? z : drop.floor_z();
}

struct Stats {
    std::size_t points = 0, vertical = 0, refined = 0;
};

void check_profile(const DropCutter& drop, double ax, double ay, double bx, double by,
                   const ProfileParams& p, Stats& stats)
{
    const std::vector<Vec3> pts = drop_profile(drop, ax, ay, bx, by, p);
    const double len = std::hypot(bx - ax, by - ay);
    REQUIRE(!pts.empty());
    CHECK(pts.front().x == Approx(ax).margin(1e-12));
    CHECK(pts.front().y == Approx(ay).margin(1e-12));
    CHECK(pts.back().x == Approx(bx).margin(1e-9));
    CHECK(pts.back().y == Approx(by).margin(1e-9));
    CHECK(pts.back().z == Approx(drop_z(drop, bx, by)).margin(1e-12));
    stats.points += pts.size();
    stats.refined += pts.size() > static_cast<std::size_t>(std::ceil(len / p.step_mm)) + 1;
    const auto along = [&](const Vec3& q) {
        return len > 0 ? ((q.x - ax) * (bx - ax) + (q.y - ay) * (by - ay)) / len : 0.0;
    };
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Vec3& q = pts[i];
        INFO("point " << i << " of " << pts.size() << " at " << q.x << " " << q.y << " " << q.z);
        // On the segment.
        const double s = along(q);
        REQUIRE(s >= -1e-9);
        REQUIRE(s <= len + 1e-9);
        if (len > 0)
            REQUIRE(std::fabs((q.x - ax) * (by - ay) - (q.y - ay) * (bx - ax)) / len < 1e-9);
        const double exact = drop_z(drop, q.x, q.y);
        if (q.z != exact) {
            // A vertical move's corner: beside a point with the same XY, and
            // above the drop-cutter (on the lower side of the jump).
            const bool beside = (i > 0 && pts[i - 1].x == q.x && pts[i - 1].y == q.y) ||
                                (i + 1 < pts.size() && pts[i + 1].x == q.x && pts[i + 1].y == q.y);
            REQUIRE(beside);
            REQUIRE(q.z > exact);
            ++stats.vertical;
        }
        if (i == 0)
            continue;
        const Vec3& o = pts[i - 1];
        const double ds = s - along(o);
        REQUIRE(ds >= -1e-12); // in order, a to b
        REQUIRE(ds <= p.step_mm * (1 + 1e-9));
        if (ds <= p.min_step_mm)
            continue; // bisection stopped: a jump it could not resolve
        // The chord's midpoint against the drop-cutter there.
        const double mx = 0.5 * (o.x + q.x), my = 0.5 * (o.y + q.y), mz = 0.5 * (o.z + q.z);
        const double z = drop_z(drop, mx, my);
        REQUIRE(z - mz <= p.below_mm + 1e-12);
        REQUIRE(mz - z <= p.above_mm + 1e-12);
    }
}

} // namespace

TEST_CASE("drop profiles are exact, ordered and within the chord limits", "[profile]")
{
    const HeightField relief = test::analytic_relief(41, 53, 0.25); // 13.25 x 10.25 mm
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> x(-1.0, 14.0), y(-1.0, 11.0);
    for (const tool::Cutter& cutter :
         {tool::Cutter::ball(3.0), tool::Cutter::flat(2.0), tool::Cutter::bull(3.0, 0.5),
          tool::Cutter::vbit(3.0, 90.0)}) {
        const DropCutter drop(relief, cutter);
        Stats stats;
        for (int k = 0; k < 40; ++k) {
            ProfileParams p;
            if (k % 2 == 1) {
                p.step_mm = 0.37;
                p.below_mm = 0.002;
                p.above_mm = 0.01;
                p.min_step_mm = 0.01;
            }
            const double ax = x(rng), ay = y(rng);
            // Some along the axes, most at random angles.
            const double bx = k % 7 == 0 ? ax : x(rng), by = k % 7 == 3 ? ay : y(rng);
            INFO(cutter.spec() << " segment " << k << " from " << ax << " " << ay << " to " << bx
                               << " " << by);
            check_profile(drop, ax, ay, bx, by, p, stats);
        }
        INFO(cutter.spec() << " points " << stats.points << " vertical " << stats.vertical
                           << " refined " << stats.refined);
        CHECK(stats.refined > 10); // the bisection does act
        if (cutter.shape() == tool::Shape::flat)
            CHECK(stats.vertical > 0); // the step makes jumps
    }
}

TEST_CASE("drop profiles of a point and off the grid", "[profile]")
{
    const HeightField relief = test::analytic_relief(21, 21, 0.5);
    const DropCutter drop(relief, tool::Cutter::ball(2.0));
    const std::vector<Vec3> one = drop_profile(drop, 3.0, 4.0, 3.0, 4.0, ProfileParams{});
    REQUIRE(one.size() == 1);
    CHECK(one[0].z == drop.at(3.0, 4.0));
    // Far from the grid nothing is in reach: the relief's floor.
    const std::vector<Vec3> off = drop_profile(drop, -20.0, -20.0, -20.0, -15.0, ProfileParams{});
    REQUIRE(off.size() == 51); // 5 mm at the 0.1 mm base step, nothing to refine
    for (const Vec3& q : off)
        REQUIRE(q.z == drop.floor_z());
}
