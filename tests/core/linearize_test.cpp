#include "basso/core/linearize.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace basso;

namespace {

constexpr double pi = std::numbers::pi;

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 d{b.x - a.x, b.y - a.y, b.z - a.z};
    const double len2 = d.x * d.x + d.y * d.y + d.z * d.z;
    double t = len2 > 0 ? ((p.x - a.x) * d.x + (p.y - a.y) * d.y + (p.z - a.z) * d.z) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    return distance(p, {a.x + t * d.x, a.y + t * d.y, a.z + t * d.z});
}

/// Largest distance of `samples` dense points of the curve (by `point`) from
/// the polyline start, pts..., brute force over every segment.
template <typename F>
double brute_force_error(const Vec3& start, const std::vector<Vec3>& pts, F point, int samples)
{
    double worst = 0.0;
    for (int k = 0; k <= samples; ++k) {
        const Vec3 p = point(static_cast<double>(k) / samples);
        double best = INFINITY;
        Vec3 a = start;
        for (const Vec3& b : pts) {
            best = std::min(best, segment_distance(p, a, b));
            a = b;
        }
        worst = std::max(worst, best);
    }
    return worst;
}

double polyline_length(const Vec3& start, const std::vector<Vec3>& pts)
{
    double length = 0;
    Vec3 a = start;
    for (const Vec3& b : pts) {
        length += distance(a, b);
        a = b;
    }
    return length;
}

ArcCurve random_arc(std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Plane plane = static_cast<Plane>(static_cast<int>(u(rng) * 3) % 3);
    const double r = std::exp(std::log(0.05) + u(rng) * std::log(100.0 / 0.05));
    const double a0 = u(rng) * 2 * pi, sweep = (u(rng) - 0.5) * 4 * pi;
    ArcCurve arc;
    arc.plane = plane;
    arc.direction = sweep < 0 ? ArcDirection::clockwise : ArcDirection::counterclockwise;
    arc.centre = from_plane({u(rng), u(rng), 0}, plane);
    const PlaneCoords c = to_plane(arc.centre, plane);
    arc.start = from_plane({c.u + r * std::cos(a0), c.v + r * std::sin(a0), 0}, plane);
    arc.end = from_plane({c.u + r * std::cos(a0 + sweep), c.v + r * std::sin(a0 + sweep),
                          u(rng) < 0.5 ? 0.0 : -3 * u(rng)},
                         plane);
    return arc;
}

} // namespace

TEST_CASE("linearized arcs stay within the chord tolerance, and use it")
{
    std::mt19937 rng(7);
    for (int i = 0; i < 60; ++i) {
        const ArcCurve arc = random_arc(rng);
        const double tolerance = i % 3 == 0 ? 0.1 : i % 3 == 1 ? 0.01 : 0.002;
        std::vector<Vec3> pts;
        linearize(arc, tolerance, pts);
        REQUIRE(!pts.empty());
        CHECK(pts.back() == arc.end);
        const double error = brute_force_error(
            arc.start, pts, [&](double t) { return arc_point(arc, t); }, 4000);
        CHECK(error <= tolerance * (1 + 1e-9));
        if (pts.size() > 2) // not more points than needed: the error is near the tolerance
            CHECK(error > 0.5 * tolerance);
    }
}

TEST_CASE("linearized splines stay within the chord tolerance")
{
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    for (int i = 0; i < 60; ++i) {
        const double z = i % 2 ? 0.0 : u(rng);
        const Bezier b{{u(rng), u(rng), z},
                       {u(rng), u(rng), z},
                       {u(rng), u(rng), z},
                       {u(rng), u(rng), i % 4 == 1 ? z + 1 : z}};
        const double tolerance = i % 2 ? 0.01 : 0.001;
        std::vector<Vec3> pts;
        linearize(b, tolerance, pts);
        CHECK(pts.back() == b.p3);
        const double error = brute_force_error(
            b.p0, pts, [&](double t) { return bezier_point(b, t); }, 4000);
        CHECK(error <= tolerance * (1 + 1e-9));
    }
}

TEST_CASE("the point cap relaxes the tolerance instead of growing without bound")
{
    ArcCurve arc;
    arc.start = {100, 0, 0};
    arc.end = arc.start; // a full turn of radius 100
    std::vector<Vec3> pts;
    linearize(arc, 1e-9, pts, 64);
    CHECK(pts.size() == 64);
    CHECK(pts.back() == arc.end);
    pts.clear();
    linearize(Bezier{{0, 0, 0}, {0, 100, 0}, {100, 100, 0}, {100, 0, 0}}, 1e-12, pts, 64);
    CHECK(pts.size() <= 64);
}

TEST_CASE("path length of a helix is its closed form; of a spline, its dense polyline")
{
    // Radius 5, three turns (P3), 3 mm down: sqrt((2 pi r turns)^2 + dz^2).
    ArcCurve helix;
    helix.plane = Plane::xy;
    helix.direction = ArcDirection::clockwise;
    helix.start = {5, 0, 0};
    helix.end = {5, 0, -3};
    helix.extra_turns = 2;
    CHECK(path_length(helix) == Approx(std::hypot(30 * pi, 3.0)).epsilon(1e-12));
    std::vector<Vec3> pts;
    linearize(helix, 1e-6, pts);
    CHECK(polyline_length(helix.start, pts) == Approx(path_length(helix)).epsilon(1e-6));
    // The same helix in G18: the length does not depend on the plane.
    ArcCurve g18 = helix;
    g18.plane = Plane::zx;
    g18.start = {0, 0, 5}; // u = Z = 5
    g18.end = {0, -3, 5};  // w = Y
    CHECK(path_length(g18) == Approx(std::hypot(30 * pi, 3.0)).epsilon(1e-12));

    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    for (int i = 0; i < 20; ++i) {
        const Bezier b{
            {u(rng), u(rng), 0}, {u(rng), u(rng), 0}, {u(rng), u(rng), 0}, {u(rng), u(rng), 0}};
        double dense = 0;
        Vec3 a = b.p0;
        for (int k = 1; k <= 200000; ++k) {
            const Vec3 p = bezier_point(b, k / 200000.0);
            dense += distance(a, p);
            a = p;
        }
        CHECK(path_length(b) == Approx(dense).epsilon(1e-6));
    }
}
