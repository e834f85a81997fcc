#include "basso/gcode/arc_fit.hpp"

#include "basso/gcode/number_format.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace basso::gcode {

using toolpath::PlaneCoords;
using toolpath::Vec3;

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

/// Signed sweep from s to e around c in the given direction (sign of `sweep`).
double sweep_around(const PlaneCoords& s, const PlaneCoords& e, double ca, double cb,
                    double intended)
{
    double sweep = std::atan2(e.b - cb, e.a - ca) - std::atan2(s.b - cb, s.a - ca);
    if (intended > 0)
        while (sweep <= 0.0)
            sweep += two_pi;
    else
        while (sweep >= 0.0)
            sweep -= two_pi;
    return sweep;
}

/// The point of the perpendicular bisector of s-e nearest to c.
void project_on_bisector(const PlaneCoords& s, const PlaneCoords& e, double& ca, double& cb)
{
    const double ma = 0.5 * (s.a + e.a), mb = 0.5 * (s.b + e.b);
    const double da = e.a - s.a, db = e.b - s.b;
    const double len2 = da * da + db * db;
    // Remove the component of (c - m) along the chord.
    const double t = ((ca - ma) * da + (cb - mb) * db) / len2;
    ca -= t * da;
    cb -= t * db;
}

} // namespace

CentreFit fit_arc_centre(const PlaneCoords& start, const PlaneCoords& end,
                         const PlaneCoords& centre, double sweep, int decimals_a, int decimals_b,
                         double tolerance)
{
    CentreFit best;
    const double chord2 =
        (end.a - start.a) * (end.a - start.a) + (end.b - start.b) * (end.b - start.b);
    if (chord2 == 0.0)
        return best;
    double ca = centre.a, cb = centre.b;
    project_on_bisector(start, end, ca, cb);
    // The rounded centre is off the bisector by up to half a quantum; a
    // neighbour may sit closer to it. Among the centres within tolerance take
    // the one nearest the true centre, else the one with the smallest error.
    // Both the true centre and its projection on the rounded ends' bisector
    // are searched around: on a short chord the rounding turns the bisector
    // and the projection lands several quanta from the true centre.
    double best_score = INFINITY;
    for (const auto& [base_a, base_b] : {std::pair{ca, cb}, std::pair{centre.a, centre.b}}) {
        const std::int64_t qa0 = quantize(base_a - start.a, decimals_a);
        const std::int64_t qb0 = quantize(base_b - start.b, decimals_b);
        for (int i = -2; i <= 2; ++i)
            for (int j = -2; j <= 2; ++j) {
                const std::int64_t qa = qa0 + i, qb = qb0 + j;
                const double oa = dequantize(qa, decimals_a), ob = dequantize(qb, decimals_b);
                const double pa = start.a + oa, pb = start.b + ob;
                const double r1 = std::hypot(oa, ob);
                const double r2 = std::hypot(end.a - pa, end.b - pb);
                const double error = std::fabs(r1 - r2);
                const double new_sweep = sweep_around(start, end, pa, pb, sweep);
                if (std::fabs(new_sweep - sweep) > 0.01)
                    continue;
                const bool ok = error <= tolerance;
                const double score = ok ? std::hypot(pa - centre.a, pb - centre.b) : error;
                if (best.ok > ok || (best.ok == ok && score >= best_score))
                    continue;
                best_score = score;
                best = {ok, qa, qb, r1, error};
            }
    }
    return best;
}

RadiusFit fit_arc_radius(const PlaneCoords& start, const PlaneCoords& end,
                         const PlaneCoords& centre, double sweep, int decimals)
{
    RadiusFit fit;
    const double chord = std::hypot(end.a - start.a, end.b - start.b);
    if (chord == 0.0)
        return fit;
    const double r = std::max(std::hypot(centre.a - start.a, centre.b - start.b), 0.5 * chord);
    std::int64_t q = quantize(r, decimals);
    while (dequantize(q, decimals) < 0.5 * chord)
        ++q;
    fit.ok = true;
    fit.q = std::fabs(sweep) > std::numbers::pi ? -q : q;
    return fit;
}

void linearize_arc(const Vec3& start, const toolpath::Arc& arc, double tolerance,
                   std::vector<Vec3>& out)
{
    const PlaneCoords s = toolpath::to_plane(start, arc.plane);
    const PlaneCoords e = toolpath::to_plane(arc.end, arc.plane);
    const PlaneCoords c = toolpath::to_plane(arc.centre, arc.plane);
    const double sweep = toolpath::arc_sweep(start, arc);
    const double r = std::hypot(s.a - c.a, s.b - c.b);
    // Chord error r (1 - cos(step / 2)) <= tolerance.
    const double step =
        r > tolerance ? 2.0 * std::acos(std::max(-1.0, 1.0 - tolerance / r)) : two_pi;
    const int n = std::clamp(static_cast<int>(std::ceil(std::fabs(sweep) / step)), 1, 1000000);
    const double a0 = std::atan2(s.b - c.b, s.a - c.a);
    const double r_end = std::hypot(e.a - c.a, e.b - c.b);
    for (int i = 1; i < n; ++i) {
        const double t = static_cast<double>(i) / n;
        const double angle = a0 + sweep * t;
        const double radius = r + (r_end - r) * t; // spreads any start/end mismatch
        const PlaneCoords p{c.a + radius * std::cos(angle), c.b + radius * std::sin(angle),
                            s.n + (e.n - s.n) * t};
        out.push_back(toolpath::from_plane(p, arc.plane));
    }
    out.push_back(arc.end);
}

void linearize_spline(const Vec3& start, const toolpath::Spline& spline, double tolerance,
                      std::vector<Vec3>& out)
{
    const double p0x = start.x, p0y = start.y;
    const double p1x = start.x + spline.first_control.x, p1y = start.y + spline.first_control.y;
    const double p2x = spline.end.x + spline.second_control.x;
    const double p2y = spline.end.y + spline.second_control.y;
    const double p3x = spline.end.x, p3y = spline.end.y;
    // |B''| <= 6 max |second differences|; chords of n equal parameter steps
    // stay within |B''| / (8 n^2) of the curve.
    const double d1 = std::hypot(p0x - 2 * p1x + p2x, p0y - 2 * p1y + p2y);
    const double d2 = std::hypot(p1x - 2 * p2x + p3x, p1y - 2 * p2y + p3y);
    const double m = 6.0 * std::max(d1, d2);
    const int n =
        std::clamp(static_cast<int>(std::ceil(std::sqrt(m / (8.0 * tolerance)))), 1, 1000000);
    for (int i = 1; i < n; ++i)
        out.push_back(toolpath::spline_point(start, spline, static_cast<double>(i) / n));
    out.push_back(spline.end);
}

} // namespace basso::gcode
