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
        break;
    case tool::Shape::tapered_ball: {
        const double a = cutter.angle() * pi / 180.0;
        m_arc = cutter.tip_radius();
        m_tangent = m_arc * std::cos(a);
        m_cone = 1.0 / std::tan(a);
        break;
    }
    default:
        break;
    }
}

double ContactProfile::t(double r) const noexcept
{
    return m_cutter.height_at(std::clamp(r - m_margin, 0.0, m_r));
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
    // d/ds t(sqrt(s^2 + p^2)) = t'(rho) s / rho is non-decreasing: bisect
    // for where it meets m (40 halvings: 1e-12 of the chord).
    double lo = -w, hi = w;
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi), rho = std::sqrt(mid * mid + p * p);
        const double d = rho > 0.0 ? slope(rho) * (mid / rho) : 0.0;
        (d < m ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double ContactProfile::along_ray(double g) const noexcept
{
    if (m_cutter.shape() == tool::Shape::flat)
        return m_reach;
    if (m_cutter.shape() == tool::Shape::ball && m_margin == 0.0)
        return m_r * g / std::sqrt(1.0 + g * g);
    double lo = 0.0, hi = m_reach;
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        (slope(mid) < g ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace basso::morph
