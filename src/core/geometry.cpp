#include "basso/core/geometry.hpp"

#include <cmath>
#include <numbers>

namespace basso {

double distance(const Vec3& a, const Vec3& b) noexcept
{
    return std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                     (b.z - a.z) * (b.z - a.z));
}

PlaneCoords to_plane(const Vec3& p, Plane plane) noexcept
{
    switch (plane) {
    case Plane::zx:
        return {p.z, p.x, p.y};
    case Plane::yz:
        return {p.y, p.z, p.x};
    case Plane::xy:
        break;
    }
    return {p.x, p.y, p.z};
}

Vec3 from_plane(const PlaneCoords& c, Plane plane) noexcept
{
    switch (plane) {
    case Plane::zx:
        return {c.v, c.w, c.u};
    case Plane::yz:
        return {c.w, c.u, c.v};
    case Plane::xy:
        break;
    }
    return {c.u, c.v, c.w};
}

double arc_sweep(const ArcCurve& arc) noexcept
{
    constexpr double two_pi = 2.0 * std::numbers::pi;
    const PlaneCoords c = to_plane(arc.centre, arc.plane);
    const PlaneCoords s = to_plane(arc.start, arc.plane);
    const PlaneCoords e = to_plane(arc.end, arc.plane);
    const double a0 = std::atan2(s.v - c.v, s.u - c.u);
    const double a1 = std::atan2(e.v - c.v, e.u - c.u);
    const bool clockwise = arc.direction == ArcDirection::clockwise;
    double sweep = clockwise ? a0 - a1 : a1 - a0;
    while (sweep <= 1e-12)
        sweep += two_pi;
    while (sweep > two_pi + 1e-12)
        sweep -= two_pi;
    if (std::hypot(s.u - e.u, s.v - e.v) < 1e-9)
        sweep = two_pi; // same ends: a full turn, as G2/G3 read it
    sweep += two_pi * arc.extra_turns;
    return clockwise ? -sweep : sweep;
}

double arc_radius(const ArcCurve& arc) noexcept
{
    const PlaneCoords c = to_plane(arc.centre, arc.plane);
    const PlaneCoords s = to_plane(arc.start, arc.plane);
    return std::hypot(s.u - c.u, s.v - c.v);
}

Vec3 arc_point(const ArcCurve& arc, double t) noexcept
{
    const PlaneCoords c = to_plane(arc.centre, arc.plane);
    const PlaneCoords s = to_plane(arc.start, arc.plane);
    const PlaneCoords e = to_plane(arc.end, arc.plane);
    const double r0 = std::hypot(s.u - c.u, s.v - c.v);
    const double r1 = std::hypot(e.u - c.u, e.v - c.v);
    const double a = std::atan2(s.v - c.v, s.u - c.u) + arc_sweep(arc) * t;
    const double r = r0 + (r1 - r0) * t;
    return from_plane({c.u + r * std::cos(a), c.v + r * std::sin(a), s.w + (e.w - s.w) * t},
                      arc.plane);
}

Vec3 bezier_point(const Bezier& b, double t) noexcept
{
    const double u = 1.0 - t;
    const double b0 = u * u * u;
    const double b1 = 3.0 * u * u * t;
    const double b2 = 3.0 * u * t * t;
    const double b3 = t * t * t;
    return {b0 * b.p0.x + b1 * b.p1.x + b2 * b.p2.x + b3 * b.p3.x,
            b0 * b.p0.y + b1 * b.p1.y + b2 * b.p2.y + b3 * b.p3.y,
            b0 * b.p0.z + b1 * b.p1.z + b2 * b.p2.z + b3 * b.p3.z};
}

} // namespace basso
