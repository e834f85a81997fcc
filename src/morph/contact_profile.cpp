// The cutter profile's 1D maximisations for edge and facet contacts
// (contact_profile.hpp).
#include "basso/morph/contact_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basso::morph {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double pi = 3.14159265358979323846;

/// Slope of the arc r -> rc - sqrt(rc^2 - x^2) at x (+inf at x >= rc).
double arc_slope(double rc, double x)
{
    const double under = rc * rc - x * x;
    return under > 0.0 ? x / std::sqrt(under) : infinity;
}

} // namespace

ContactProfile::ContactProfile(const tool::Cutter& cutter, double margin_mm)
    : m_cutter(cutter), m_r(cutter.radius()), m_margin(std::max(0.0, margin_mm)),
      m_reach(m_r + m_margin)
{
    switch (cutter.shape()) {
    case tool::Shape::bull:
        m_arc = cutter.corner_radius();
        m_flat = m_r - m_arc;
        break;
    case tool::Shape::vbit:
        m_flat = cutter.tip_radius();
        m_cone = 1.0 / std::tan(cutter.angle() * pi / 360.0);
        m_rise = std::tan(cutter.angle() * pi / 360.0);
        break;
    case tool::Shape::tapered_ball: {
        const double a = cutter.angle() * pi / 180.0;
        m_arc = cutter.tip_radius();
        m_tangent = m_arc * std::cos(a);
        m_cone = 1.0 / std::tan(a);
        m_rise = std::tan(a);
        m_knee = m_arc * (1.0 - std::sin(a));
        break;
    }
    default:
        break;
    }
}

double ContactProfile::t(double r) const noexcept
{
    return base_t(std::clamp(r - m_margin, 0.0, m_r));
}

double ContactProfile::base_t(double r) const noexcept
{
    // tool::Cutter::height_at with its angle functions computed once (it
    // evaluates tan, sin and cos per call: most of a tapered ball's drop).
    const auto arc = [](double rc, double x) {
        return rc - std::sqrt(std::max(rc * rc - x * x, 0.0));
    };
    switch (m_cutter.shape()) {
    case tool::Shape::flat:
        return 0.0;
    case tool::Shape::ball:
        return arc(m_r, r);
    case tool::Shape::bull:
        return r <= m_flat ? 0.0 : arc(m_arc, r - m_flat);
    case tool::Shape::vbit:
        return r <= m_flat ? 0.0 : (r - m_flat) / m_rise;
    case tool::Shape::tapered_ball:
        return r <= m_tangent ? arc(m_arc, r) : m_knee + (r - m_tangent) / m_rise;
    }
    return m_cutter.height_at(r);
}

double ContactProfile::base_slope(double r) const noexcept
{
    switch (m_cutter.shape()) {
    case tool::Shape::flat:
        return 0.0;
    case tool::Shape::ball:
        return arc_slope(m_r, r);
    case tool::Shape::bull:
        return r < m_flat ? 0.0 : arc_slope(m_arc, r - m_flat);
    case tool::Shape::vbit:
        return r < m_flat ? 0.0 : m_cone;
    case tool::Shape::tapered_ball:
        return r < m_tangent ? arc_slope(m_arc, r) : m_cone;
    }
    return 0.0;
}

double ContactProfile::slope(double r) const noexcept
{
    return r < m_margin ? 0.0 : base_slope(r - m_margin);
}

double ContactProfile::curvature(double r) const noexcept
{
    if (r < m_margin)
        return 0.0;
    r -= m_margin;
    // The arc r -> rc - sqrt(rc^2 - x^2): rc^2 / (rc^2 - x^2)^(3/2).
    const auto arc = [](double rc, double x) {
        const double under = rc * rc - x * x;
        return under > 0.0 ? rc * rc / (under * std::sqrt(under))
                           : std::numeric_limits<double>::infinity();
    };
    switch (m_cutter.shape()) {
    case tool::Shape::ball:
        return arc(m_r, r);
    case tool::Shape::bull:
        return r < m_flat ? 0.0 : arc(m_arc, r - m_flat);
    case tool::Shape::tapered_ball:
        return r < m_tangent ? arc(m_arc, r) : 0.0;
    default:
        return 0.0;
    }
}

double ContactProfile::hessian_bound(double lo, double hi) const noexcept
{
    // x = r - margin on the base profile (t_m = 0 for x <= 0, and t_m' is 0
    // there and continuous at x = 0 for the ball, bull and tapered ball).
    // On an arc rc - sqrt(rc^2 - x^2), t'' = rc^2 / (rc^2 - x^2)^(3/2)
    // grows with x, and t'(x) / r <= t'(x) / x = 1 / sqrt(rc^2 - x^2) <= t''
    // (r >= x; for the bull, x measured from the flat's edge, nearer still):
    // the radial curvature is the larger eigenvalue, largest at hi. On a cone
    // t'' = 0 and t' / r = cone / r: largest at lo. A V-bit's t' jumps at its
    // tip's edge (at the apex for a sharp one): no bound across it, but on
    // the cone's side alone t_m = cone (|q| - edge) is smooth.
    if (!(hi <= m_reach) || lo < 0.0 || lo > hi)
        return infinity;
    const double xlo = lo - m_margin, xhi = hi - m_margin;
    if (xhi < 0.0)
        return 0.0;
    const auto arc = [](double rc, double x) {
        const double under = rc * rc - x * x;
        return under > 0.0 ? rc * rc / (under * std::sqrt(under)) : infinity;
    };
    double k = infinity;
    switch (m_cutter.shape()) {
    case tool::Shape::flat:
        k = 0.0;
        break;
    case tool::Shape::ball:
        k = arc(m_r, xhi);
        break;
    case tool::Shape::bull:
        k = xhi <= m_flat ? 0.0 : arc(m_arc, xhi - m_flat);
        break;
    case tool::Shape::vbit:
        k = xhi <= m_flat ? 0.0 : xlo < m_flat || !(lo > 0.0) ? infinity : m_cone / lo;
        break;
    case tool::Shape::tapered_ball:
        if (xhi <= m_tangent)
            k = arc(m_arc, xhi);
        else if (xlo >= m_tangent)
            k = m_cone / lo;
        else
            k = arc(m_arc, m_tangent); // >= cone / r beyond the tangent: t'(tangent) / tangent
        break;
    }
    return k * (1.0 + 1e-9);
}

double ContactProfile::along_line(double m, double p, double w) const noexcept
{
    return along_line(m, p, w, -w, w);
}

double ContactProfile::along_line(double m, double p, double w, double lo, double hi) const noexcept
{
    const tool::Shape shape = m_cutter.shape();
    if (shape == tool::Shape::flat ||
        (m_margin == 0.0 &&
         (shape == tool::Shape::ball || (shape == tool::Shape::vbit && m_flat == 0.0))))
        return std::clamp(closed_line(m, p, w), lo, hi);
    return solve_line(m, p, w, lo, hi);
}

double ContactProfile::closed_line(double m, double p, double w) const noexcept
{
    switch (m_cutter.shape()) {
    case tool::Shape::flat:
        return m > 0.0 ? w : m < 0.0 ? -w : 0.0;
    case tool::Shape::ball:
        // The ball cut by the line is a circle of radius w.
        return m * w / std::sqrt(1.0 + m * m);
    case tool::Shape::vbit: { // sharp: the cone cut by the line is a hyperbola
        const double q = m / m_cone;
        if (std::abs(q) >= 1.0)
            return q > 0.0 ? w : -w;
        return std::clamp(p * q / std::sqrt(1.0 - q * q), -w, w);
    }
    default:
        return solve_line(m, p, w, -w, w);
    }
}

double ContactProfile::solve_line(double m, double p, double w, double lo, double hi) const noexcept
{
    // d/ds t(sqrt(s^2 + p^2)) = t'(rho) s / rho is non-decreasing: find
    // where it meets m by Newton's method on a bracket (a step that leaves
    // it or does not halve the last one bisects instead, so jumps of t' and
    // its infinite slope at a ball's rim are safe), to ~1e-12 of the chord
    // or where the mismatch is below 1e-13 (the value is then off by at most
    // that times the chord: the objective's derivative is the mismatch).
    const auto f = [&](double s, double& df) {
        const double rho = std::sqrt(s * s + p * p);
        if (!(rho > 0.0)) {
            df = curvature(0.0);
            return -m;
        }
        const double k = slope(rho), u = s / rho;
        // d/ds (t'(rho) s / rho) = t''(rho) u^2 + t'(rho) p^2 / rho^3.
        df = curvature(rho) * u * u + k * (p * p) / (rho * rho * rho);
        return k * u - m;
    };
    const auto mismatch = [&](double s) {
        const double rho = std::sqrt(s * s + p * p);
        return (rho > 0.0 ? slope(rho) * (s / rho) : 0.0) - m;
    };
    if (!(mismatch(lo) < 0.0))
        return lo;
    if (mismatch(hi) < 0.0)
        return hi;
    // A first guess: the plain ball's closed form (within about the margin).
    double s = 0.0;
    if (m_cutter.shape() == tool::Shape::ball && p < m_r)
        s = m * std::sqrt(m_r * m_r - p * p) / std::sqrt(1.0 + m * m);
    if (!(s > lo && s < hi))
        s = 0.5 * (lo + hi);
    double last_step = hi - lo;
    for (int i = 0; i < 200; ++i) {
        double df = 0.0;
        const double fs = f(s, df);
        if (std::fabs(fs) <= 1e-13)
            return s;
        (fs < 0.0 ? lo : hi) = s;
        if (hi - lo <= 1e-12 * w)
            break;
        double next = s - fs / df;
        if (!(next > lo && next < hi) || !(std::fabs(next - s) < 0.5 * last_step))
            next = 0.5 * (lo + hi);
        last_step = std::fabs(next - s);
        s = next;
    }
    return 0.5 * (lo + hi);
}

double ContactProfile::along_ray(double g) const noexcept
{
    // t_m' is 0 out to the margin, then the base profile's slope: where it
    // meets g, in closed form for every shape.
    if (!(g > 0.0))
        return 0.0;
    const auto arc = [g](double rc) { return rc * g / std::sqrt(1.0 + g * g); };
    double r = m_reach;
    switch (m_cutter.shape()) {
    case tool::Shape::flat:
        r = m_reach;
        break;
    case tool::Shape::ball:
        r = m_margin + arc(m_r);
        break;
    case tool::Shape::bull:
        r = m_margin + m_flat + arc(m_arc);
        break;
    case tool::Shape::vbit:
        r = g <= m_cone ? m_margin + m_flat : m_reach;
        break;
    case tool::Shape::tapered_ball:
        r = g <= m_cone ? m_margin + arc(m_arc) : m_reach;
        break;
    }
    return std::min(r, m_reach);
}

} // namespace basso::morph
