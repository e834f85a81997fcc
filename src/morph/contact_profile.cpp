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

double ContactProfile::along_line(double m, double p, double w) const noexcept
{
    if (m_margin == 0.0 || m_cutter.shape() == tool::Shape::flat) {
        switch (m_cutter.shape()) {
        case tool::Shape::flat:
            return m > 0.0 ? w : m < 0.0 ? -w : 0.0;
        case tool::Shape::ball:
            // The ball cut by the line is a circle of radius w.
            return m * w / std::sqrt(1.0 + m * m);
        case tool::Shape::vbit:
            if (m_flat == 0.0) {
                const double q = m / m_cone;
                if (std::abs(q) >= 1.0)
                    return q > 0.0 ? w : -w;
                return std::clamp(p * q / std::sqrt(1.0 - q * q), -w, w);
            }
            break;
        default:
            break;
        }
    }
    // d/ds t(sqrt(s^2 + p^2)) = t'(rho) s / rho is non-decreasing: find
    // where it meets m by regula falsi with the Illinois halving (superlinear,
    // and it keeps a bracket, so jumps of t' are safe), to ~1e-12 of the
    // chord or where the mismatch is below 1e-13 (the value is then off by at
    // most that times the chord: the derivative of the objective is the mismatch).
    const auto f = [&](double s) {
        const double rho = std::sqrt(s * s + p * p);
        return (rho > 0.0 ? slope(rho) * (s / rho) : 0.0) - m;
    };
    double lo = -w, hi = w;
    double flo = f(lo), fhi = f(hi);
    if (!(flo < 0.0))
        return lo;
    if (fhi < 0.0)
        return hi;
    if (fhi == std::numeric_limits<double>::infinity())
        fhi = 1e300; // the ball's rim: t' = inf; any large value keeps the bracket
    // A ball grown by the margin: the plain ball's closed form is a close
    // first guess (within about the margin).
    double guess = std::numeric_limits<double>::quiet_NaN();
    if (m_cutter.shape() == tool::Shape::ball && p < m_r)
        guess = m * std::sqrt(m_r * m_r - p * p) / std::sqrt(1.0 + m * m);
    int side = 0;
    double last = hi - lo;
    bool bisect = false;
    for (int i = 0; i < 200 && hi - lo > 1e-12 * w; ++i) {
        double s = (lo * fhi - hi * flo) / (fhi - flo);
        if (i == 0 && guess > lo && guess < hi)
            s = guess;
        if (bisect || !(s > lo && s < hi))
            s = 0.5 * (lo + hi);
        const double fs = f(s);
        if (std::fabs(fs) <= 1e-13)
            return s;
        if (fs < 0.0) {
            lo = s;
            flo = fs;
            if (side == -1)
                fhi *= 0.5;
            side = -1;
        } else {
            hi = s;
            fhi = std::min(fs, 1e300);
            if (side == 1)
                flo *= 0.5;
            side = 1;
        }
        // A step that did not halve the bracket: bisect next (at least
        // halving every two steps however f bends).
        bisect = !bisect && hi - lo > 0.5 * last;
        last = hi - lo;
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
