// Arcs in the vertical scan plane of a raster pass (XZ or YZ): a pass is a
// graph z(s) over its direction, so an arc fits when the circle through
// three of its points, read as a graph, stays within the bounds at every
// point and every chord midpoint between.
#include "fit_arcs.hpp"

#include <cmath>

namespace basso::toolpath::detail {

std::size_t vertical_run_for_arcs(const std::vector<Vec3>& p, std::size_t i, double below,
                                  double above);

namespace {

struct Circle {
    double a = 0, b = 0, r = 0; // centre (s, z) and radius
    bool upper = true;          // the arc is the upper half: z = b + sqrt(...)
    bool ok = false;
};

Circle circle_through(double s0, double z0, double s1, double z1, double s2, double z2)
{
    Circle c;
    const double d = 2.0 * (s0 * (z1 - z2) + s1 * (z2 - z0) + s2 * (z0 - z1));
    if (std::fabs(d) < 1e-15)
        return c;
    const double q0 = s0 * s0 + z0 * z0, q1 = s1 * s1 + z1 * z1, q2 = s2 * s2 + z2 * z2;
    c.a = (q0 * (z1 - z2) + q1 * (z2 - z0) + q2 * (z0 - z1)) / d;
    c.b = (q0 * (s2 - s1) + q1 * (s0 - s2) + q2 * (s1 - s0)) / d;
    c.r = std::hypot(s0 - c.a, z0 - c.b);
    c.upper = z1 > c.b;
    c.ok = std::isfinite(c.r);
    return c;
}

struct Scan {
    std::vector<double> s, z;
};

/// z of the circle read as a graph at s; NaN off the circle's span.
double graph(const Circle& c, double s)
{
    const double q = c.r * c.r - (s - c.a) * (s - c.a);
    if (q < 0)
        return std::nan("");
    return c.upper ? c.b + std::sqrt(q) : c.b - std::sqrt(q);
}

bool within(double d, const FitParams& p)
{
    return d >= -p.below_mm && d <= p.above_mm;
}

/// The circle through i, (i+k)/2, k if it fits every point and midpoint.
Circle arc_fit(const Scan& sc, std::size_t i, std::size_t k, const FitParams& p)
{
    const std::size_t m = (i + k) / 2;
    Circle c = circle_through(sc.s[i], sc.z[i], sc.s[m], sc.z[m], sc.s[k], sc.z[k]);
    if (!c.ok || c.r < p.min_arc_radius_mm || c.r > p.max_arc_radius_mm)
        return Circle{};
    // Each of the three points must lie on the chosen half of the circle.
    for (std::size_t j : {i, m, k})
        if ((sc.z[j] - c.b) * (c.upper ? 1 : -1) < -1e-12)
            return Circle{};
    for (std::size_t j = i; j < k; ++j) {
        if (!(sc.s[j + 1] - sc.s[j] > 1e-9))
            return Circle{};
        const double zj = graph(c, sc.s[j]);
        const double zm = graph(c, 0.5 * (sc.s[j] + sc.s[j + 1]));
        if (!within(zj - sc.z[j], p) || !within(zm - 0.5 * (sc.z[j] + sc.z[j + 1]), p))
            return Circle{};
    }
    return c;
}

/// Largest k > i + 1 with an arc from i to k (0 if none): doubling, then bisection.
std::size_t longest_arc(const Scan& sc, std::size_t i, const FitParams& p)
{
    const std::size_t n = sc.s.size();
    std::size_t good = 0, step = 2;
    std::size_t bad = n;
    while (i + step < n) {
        if (arc_fit(sc, i, i + step, p).ok) {
            good = i + step;
            step *= 2;
        } else {
            bad = i + step;
            break;
        }
    }
    if (good == 0)
        return 0;
    if (bad == n)
        bad = n; // try the tail too
    std::size_t lo = good, hi = std::min(bad, n);
    while (hi - lo > 1) {
        const std::size_t mid = (lo + hi) / 2;
        if (arc_fit(sc, i, mid, p).ok)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

} // namespace

void fit_with_arcs(const Pass& pass, const FitParams& params, FittedPass& out)
{
    const std::vector<Vec3>& p = pass.points;
    if (pass.plane == PassPlane::horizontal) {
        const std::vector<Vec3> kept = fit_lines(p, params, false);
        for (std::size_t k = 1; k < kept.size(); ++k)
            out.moves.push_back(Line{kept[k]});
        return;
    }
    const bool xz = pass.plane == PassPlane::vertical_xz;
    Scan sc;
    const double sign =
        p.size() > 1 && (xz ? p.back().x < p.front().x : p.back().y < p.front().y) ? -1.0 : 1.0;
    for (const Vec3& q : p) {
        sc.s.push_back(sign * (xz ? q.x : q.y));
        sc.z.push_back(q.z);
    }
    const Plane plane = xz ? Plane::zx : Plane::yz;
    std::size_t i = 0;
    while (i + 1 < p.size()) {
        const std::size_t k_line = vertical_run_for_arcs(p, i, params.below_mm, params.above_mm);
        const std::size_t k_arc = longest_arc(sc, i, params);
        if (k_arc > k_line + 1) {
            const Circle c = arc_fit(sc, i, k_arc, params);
            Vec3 centre = p[i];
            (xz ? centre.x : centre.y) = sign * c.a;
            centre.z = c.b;
            const std::size_t m = (i + k_arc) / 2;
            const PlaneCoords a0 = to_plane(p[i], plane), a1 = to_plane(p[m], plane),
                              a2 = to_plane(p[k_arc], plane);
            const double cross = (a1.u - a0.u) * (a2.v - a1.v) - (a1.v - a0.v) * (a2.u - a1.u);
            out.moves.push_back(
                Arc{plane, cross > 0 ? ArcDirection::counterclockwise : ArcDirection::clockwise,
                    centre, p[k_arc]});
            i = k_arc;
        } else {
            out.moves.push_back(Line{p[k_line]});
            i = k_line;
        }
    }
}

} // namespace basso::toolpath::detail
