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

/// Whether a centre keeps the arc's sweep (to 0.01 rad), cheaply where a
/// bound settles it: seen from a centre moved by delta, a point at distance r
/// turns by at most asin(delta / r) <= 1.01 delta / r (delta <= r / 10), so
/// within that turn of the sweep around the true centre, and away from the
/// ends of the sweep's range (where it would wrap), the check passes without
/// its two arctangents (the writer checks 50 centres an arc: the 1600-px
/// plaque job's arcs took 0.25 CPU-s in them).
class SweepCheck {
public:
    SweepCheck(const PlaneCoords& s, const PlaneCoords& e, const PlaneCoords& centre, double sweep)
        : m_s(s), m_e(e), m_sweep(sweep)
    {
        const double around = sweep_around(s, e, centre.u, centre.v, sweep);
        m_off = std::fabs(around - sweep);
        m_room =
            std::min(around - (sweep > 0 ? 0.0 : -two_pi), (sweep > 0 ? two_pi : 0.0) - around);
        m_inv_s = 1.0 / std::hypot(s.u - centre.u, s.v - centre.v);
        m_inv_e = 1.0 / std::hypot(e.u - centre.u, e.v - centre.v);
    }

    /// The centre (pa, pb), `delta` from the true one.
    bool keeps(double pa, double pb, double delta) const
    {
        constexpr double margin = 1e-9; // far above the arctangents' rounding
        if (delta * std::max(m_inv_s, m_inv_e) <= 0.1) {
            const double turn = 1.01 * delta * (m_inv_s + m_inv_e);
            if (m_off + turn <= 0.01 - margin && turn < m_room - margin)
                return true;
        }
        return !(std::fabs(sweep_around(m_s, m_e, pa, pb, m_sweep) - m_sweep) > 0.01);
    }

private:
    const PlaneCoords& m_s;
    const PlaneCoords& m_e;
    double m_sweep;
    double m_off = 0.0, m_room = 0.0, m_inv_s = 0.0, m_inv_e = 0.0;
};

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
    const SweepCheck sweep_check(start, end, centre, sweep);
    // The rounded centre is off the bisector by up to half a quantum; a
    // neighbour may sit closer to it. Among the centres within tolerance take
    // the one nearest the true centre, else the one with the smallest error.
    // Both the true centre and its projection on the rounded ends' bisector
    // are searched around: on a short chord the rounding turns the bisector
    // and the projection lands several quanta from the true centre. (A
    // centre both searches reach is judged once: again, it could not win.)
    double best_score = INFINITY;
    std::int64_t first_a = 0, first_b = 0;
    bool first = true;
    for (const auto& [base_a, base_b] : {std::pair{ca, cb}, std::pair{centre.u, centre.v}}) {
        const std::int64_t qa0 = quantize(base_a - start.u, decimals_a);
        const std::int64_t qb0 = quantize(base_b - start.v, decimals_b);
        for (int i = -2; i <= 2; ++i)
            for (int j = -2; j <= 2; ++j) {
                const std::int64_t qa = qa0 + i, qb = qb0 + j;
                if (!first && std::abs(qa - first_a) <= 2 && std::abs(qb - first_b) <= 2)
                    continue;
                const double oa = dequantize(qa, decimals_a), ob = dequantize(qb, decimals_b);
                const double pa = start.u + oa, pb = start.v + ob;
                const double distance = std::hypot(pa - centre.u, pb - centre.v);
                if (best.ok && distance >= best_score)
                    continue; // cannot win, within tolerance or not
                const double r1 = std::hypot(oa, ob);
                const double r2 = std::hypot(end.u - pa, end.v - pb);
                const double error = std::fabs(r1 - r2);
                const bool ok = error <= tolerance;
                const double score = ok ? distance : error;
                if (best.ok > ok || (best.ok == ok && score >= best_score))
                    continue;
                if (!sweep_check.keeps(pa, pb, distance)) // only a centre that would win
                    continue;
                best_score = score;
                best = {ok, qa, qb, r1, error};
            }
        first_a = qa0;
        first_b = qb0;
        first = false;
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
