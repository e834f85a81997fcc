#include "basso/gcode/arc_fit.hpp"

#include "basso/gcode/number_format.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace basso::gcode {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

/// Signed sweep from s to e around c in the given direction (sign of `sweep`).
double sweep_around(const PlaneCoords& s, const PlaneCoords& e, double ca, double cb,
                    double intended)
{
    double sweep = std::atan2(e.v - cb, e.u - ca) - std::atan2(s.v - cb, s.u - ca);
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
    const double ma = 0.5 * (s.u + e.u), mb = 0.5 * (s.v + e.v);
    const double da = e.u - s.u, db = e.v - s.v;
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
        (end.u - start.u) * (end.u - start.u) + (end.v - start.v) * (end.v - start.v);
    if (chord2 == 0.0)
        return best;
    double ca = centre.u, cb = centre.v;
    project_on_bisector(start, end, ca, cb);
    // The rounded centre is off the bisector by up to half a quantum; a
    // neighbour may sit closer to it. Among the centres within tolerance take
    // the one nearest the true centre, else the one with the smallest error.
    // Both the true centre and its projection on the rounded ends' bisector
    // are searched around: on a short chord the rounding turns the bisector
    // and the projection lands several quanta from the true centre.
    double best_score = INFINITY;
    for (const auto& [base_a, base_b] : {std::pair{ca, cb}, std::pair{centre.u, centre.v}}) {
        const std::int64_t qa0 = quantize(base_a - start.u, decimals_a);
        const std::int64_t qb0 = quantize(base_b - start.v, decimals_b);
        for (int i = -2; i <= 2; ++i)
            for (int j = -2; j <= 2; ++j) {
                const std::int64_t qa = qa0 + i, qb = qb0 + j;
                const double oa = dequantize(qa, decimals_a), ob = dequantize(qb, decimals_b);
                const double pa = start.u + oa, pb = start.v + ob;
                const double r1 = std::hypot(oa, ob);
                const double r2 = std::hypot(end.u - pa, end.v - pb);
                const double error = std::fabs(r1 - r2);
                const double new_sweep = sweep_around(start, end, pa, pb, sweep);
                if (std::fabs(new_sweep - sweep) > 0.01)
                    continue;
                const bool ok = error <= tolerance;
                const double score = ok ? std::hypot(pa - centre.u, pb - centre.v) : error;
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
    const double chord = std::hypot(end.u - start.u, end.v - start.v);
    if (chord == 0.0)
        return fit;
    const double r = std::max(std::hypot(centre.u - start.u, centre.v - start.v), 0.5 * chord);
    std::int64_t q = quantize(r, decimals);
    while (dequantize(q, decimals) < 0.5 * chord)
        ++q;
    fit.ok = true;
    fit.q = std::fabs(sweep) > std::numbers::pi ? -q : q;
    return fit;
}

} // namespace basso::gcode
