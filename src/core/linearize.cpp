#include "basso/core/linearize.hpp"

#include <algorithm>
#include <cmath>

namespace basso {

namespace {

Vec3 lerp(const Vec3& a, const Vec3& b, double t)
{
    return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t};
}

/// Distance of p from the line through a and b (from a if they coincide).
double off_chord(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 d{b.x - a.x, b.y - a.y, b.z - a.z};
    const Vec3 q{p.x - a.x, p.y - a.y, p.z - a.z};
    const double len2 = d.x * d.x + d.y * d.y + d.z * d.z;
    if (len2 < 1e-24)
        return std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    const Vec3 cross{q.y * d.z - q.z * d.y, q.z * d.x - q.x * d.z, q.x * d.y - q.y * d.x};
    return std::sqrt((cross.x * cross.x + cross.y * cross.y + cross.z * cross.z) / len2);
}

void subdivide(const Bezier& b, double tolerance, int depth, std::vector<Vec3>& out)
{
    const double flat = std::max(off_chord(b.p1, b.p0, b.p3), off_chord(b.p2, b.p0, b.p3));
    if (flat <= tolerance || depth <= 0) {
        out.push_back(b.p3);
        return;
    }
    const Vec3 a = lerp(b.p0, b.p1, 0.5), m = lerp(b.p1, b.p2, 0.5), c = lerp(b.p2, b.p3, 0.5);
    const Vec3 ab = lerp(a, m, 0.5), mc = lerp(m, c, 0.5), mid = lerp(ab, mc, 0.5);
    subdivide({b.p0, a, ab, mid}, tolerance, depth - 1, out);
    subdivide({mid, mc, c, b.p3}, tolerance, depth - 1, out);
}

} // namespace

void linearize(const ArcCurve& arc, double tolerance_mm, std::vector<Vec3>& out,
               std::size_t max_points)
{
    const PlaneCoords c = to_plane(arc.centre, arc.plane);
    const PlaneCoords s = to_plane(arc.start, arc.plane);
    const PlaneCoords e = to_plane(arc.end, arc.plane);
    const double r0 = std::hypot(s.u - c.u, s.v - c.v), r1 = std::hypot(e.u - c.u, e.v - c.v);
    const double r = std::max(r0, r1);
    const double sweep = arc_sweep(arc);
    // Chord error of a step dphi: r (1 - cos(dphi / 2)) <= tolerance.
    const double ratio = r > 0.0 ? std::clamp(1.0 - tolerance_mm / r, -1.0, 1.0) : -1.0;
    const double step = std::max(2.0 * std::acos(ratio), 1e-9);
    const double wanted = std::ceil(std::fabs(sweep) / step);
    const auto n = static_cast<std::size_t>(
        std::clamp(wanted, 1.0, static_cast<double>(std::max<std::size_t>(max_points, 1))));
    out.reserve(out.size() + n);
    // arc_point's formula, with the frame computed once.
    const double a0 = std::atan2(s.v - c.v, s.u - c.u);
    for (std::size_t i = 1; i < n; ++i) {
        const double t = static_cast<double>(i) / static_cast<double>(n);
        const double a = a0 + sweep * t, radius = r0 + (r1 - r0) * t;
        out.push_back(from_plane(
            {c.u + radius * std::cos(a), c.v + radius * std::sin(a), s.w + (e.w - s.w) * t},
            arc.plane));
    }
    out.push_back(arc.end);
}

void linearize(const Bezier& curve, double tolerance_mm, std::vector<Vec3>& out,
               std::size_t max_points)
{
    // Depth d gives at most 2^d points.
    int depth = 0;
    while (depth < 22 && (std::size_t{2} << depth) <= max_points)
        ++depth;
    const std::size_t first = out.size();
    subdivide(curve, tolerance_mm, depth, out);
    if (out.size() > first)
        out.back() = curve.p3;
}

double path_length(const ArcCurve& arc) noexcept
{
    const PlaneCoords c = to_plane(arc.centre, arc.plane);
    const PlaneCoords s = to_plane(arc.start, arc.plane);
    const PlaneCoords e = to_plane(arc.end, arc.plane);
    const double r0 = std::hypot(s.u - c.u, s.v - c.v), r1 = std::hypot(e.u - c.u, e.v - c.v);
    const double planar = 0.5 * (r0 + r1) * std::fabs(arc_sweep(arc));
    return std::hypot(planar, e.w - s.w);
}

double path_length(const Bezier& curve)
{
    std::vector<Vec3> points;
    linearize(curve, 1e-4, points, std::size_t{1} << 16);
    double length = 0.0;
    Vec3 previous = curve.p0;
    for (const Vec3& p : points) {
        length += distance(previous, p);
        previous = p;
    }
    return length;
}

} // namespace basso
