#include "basso/core/geometry.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace basso;

namespace {

constexpr double pi = std::numbers::pi;
constexpr Plane planes[] = {Plane::xy, Plane::zx, Plane::yz};

Vec3 cross(const Vec3& a, const Vec3& b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// The arc of radius r around (cu, cv) from angle a0 to a0 + sweep, w from w0 to w1.
ArcCurve plane_arc(Plane plane, double cu, double cv, double r, double a0, double sweep, double w0,
                   double w1)
{
    ArcCurve arc;
    arc.plane = plane;
    arc.direction = sweep < 0 ? ArcDirection::clockwise : ArcDirection::counterclockwise;
    arc.centre = from_plane({cu, cv, 0.0}, plane);
    arc.start = from_plane({cu + r * std::cos(a0), cv + r * std::sin(a0), w0}, plane);
    arc.end = from_plane({cu + r * std::cos(a0 + sweep), cv + r * std::sin(a0 + sweep), w1}, plane);
    return arc;
}

} // namespace

TEST_CASE("plane axes are right-handed and as G17 / G18 / G19 name them")
{
    const Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    CHECK(from_plane({1, 0, 0}, Plane::xy) == x);
    CHECK(from_plane({0, 1, 0}, Plane::xy) == y);
    CHECK(from_plane({1, 0, 0}, Plane::zx) == z); // G18: u = Z, v = X, w = Y
    CHECK(from_plane({0, 1, 0}, Plane::zx) == x);
    CHECK(from_plane({1, 0, 0}, Plane::yz) == y); // G19: u = Y, v = Z, w = X
    CHECK(from_plane({0, 1, 0}, Plane::yz) == z);
    for (const Plane plane : planes) {
        const Vec3 u = from_plane({1, 0, 0}, plane), v = from_plane({0, 1, 0}, plane);
        CHECK(cross(u, v) == from_plane({0, 0, 1}, plane));
        const Vec3 p{1.25, -3.5, 7.0};
        CHECK(from_plane(to_plane(p, plane), plane) == p);
    }
}

TEST_CASE("arc sweep in all three planes: both directions, full circles, turns, helices")
{
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (const Plane plane : planes)
        for (int i = 0; i < 200; ++i) {
            const double r = 0.01 + 50 * u(rng);
            const double a0 = (u(rng) - 0.5) * 4 * pi;
            double sweep = (u(rng) - 0.5) * 4 * pi;
            if (std::fabs(sweep) < 1e-3)
                sweep = 1.0;
            const double w1 = i % 2 ? -5 * u(rng) : 0.0; // every second one a helix
            const ArcCurve arc = plane_arc(plane, 3 * u(rng), -2 * u(rng), r, a0, sweep, 0.0, w1);
            CHECK(arc_sweep(arc) == Approx(sweep).margin(1e-9));
            CHECK(arc_radius(arc) == Approx(r));
            // Points: on the circle at the angle, w linear, exact ends.
            for (const double t : {0.0, 0.25, 0.5, 1.0}) {
                const PlaneCoords p = to_plane(arc_point(arc, t), plane);
                const PlaneCoords c = to_plane(arc.centre, plane);
                const PlaneCoords s = to_plane(arc.start, plane);
                const double a = a0 + sweep * t;
                CHECK(p.u == Approx(c.u + r * std::cos(a)).margin(1e-9));
                CHECK(p.v == Approx(c.v + r * std::sin(a)).margin(1e-9));
                CHECK(p.w == Approx(s.w + (w1 - s.w) * t).margin(1e-12));
            }
        }
    for (const Plane plane : planes)
        for (const double sign : {1.0, -1.0}) {
            ArcCurve full = plane_arc(plane, 1, 2, 4, 0.3, sign * 2 * pi, 0, -1);
            full.end =
                from_plane({to_plane(full.start, plane).u, to_plane(full.start, plane).v, -1},
                           plane); // exactly the start in the plane: a whole turn
            CHECK(arc_sweep(full) == Approx(sign * 2 * pi));
            full.extra_turns = 2;
            CHECK(arc_sweep(full) == Approx(sign * 6 * pi));
            // Quarter turns land where G2 / G3 put them.
            const ArcCurve quarter = plane_arc(plane, 0, 0, 1, 0, sign * pi / 2, 0, 0);
            const PlaneCoords mid = to_plane(arc_point(quarter, 0.5), plane);
            CHECK(mid.u == Approx(std::sqrt(0.5)));
            CHECK(mid.v == Approx(sign * std::sqrt(0.5)));
        }
    // G3 in G18 turns from +Z towards +X (seen from +Y), as LinuxCNC.
    ArcCurve g18;
    g18.plane = Plane::zx;
    g18.start = {0, 0, 1};
    g18.end = {1, 0, 0};
    CHECK(arc_sweep(g18) == Approx(pi / 2));
    g18.direction = ArcDirection::clockwise;
    CHECK(arc_sweep(g18) == Approx(-1.5 * pi));
}

TEST_CASE("Bezier points match de Casteljau's construction")
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    const auto lerp = [](const Vec3& a, const Vec3& b, double t) {
        return Vec3{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t};
    };
    for (int i = 0; i < 100; ++i) {
        const Bezier b{{u(rng), u(rng), u(rng)},
                       {u(rng), u(rng), u(rng)},
                       {u(rng), u(rng), u(rng)},
                       {u(rng), u(rng), u(rng)}};
        CHECK(bezier_point(b, 0.0) == b.p0);
        CHECK(bezier_point(b, 1.0) == b.p3);
        for (const double t : {0.1, 0.5, 0.77}) {
            const Vec3 a = lerp(b.p0, b.p1, t), m = lerp(b.p1, b.p2, t), c = lerp(b.p2, b.p3, t);
            const Vec3 expected = lerp(lerp(a, m, t), lerp(m, c, t), t);
            CHECK(distance(bezier_point(b, t), expected) < 1e-12);
        }
    }
}
