#include "parser_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace basso::gcode::detail {

PlaneCoords centre_from_radius(const PlaneCoords& a, const PlaneCoords& b, double r, bool clockwise)
{
    const double du = b.u - a.u, dv = b.v - a.v;
    const double chord = std::hypot(du, dv);
    if (std::abs(r) < 1e-6)
        throw std::domain_error("zero-radius arc (R0)");
    if (chord < 1e-9)
        throw std::domain_error("R-form arc with the same start and end point");
    double half = 0.5 * chord;
    double radius = std::abs(r);
    if (radius < half) {
        if (half - radius > 0.01 + 1e-4 * radius)
            throw std::domain_error(
                "arc radius is shorter than half the distance between its ends");
        radius = half;
    }
    const double h = std::sqrt(std::max(0.0, radius * radius - half * half));
    // Left normal of the chord; a counter-clockwise arc under 180 degrees has
    // its centre on the left; clockwise or a negative R (over 180) flip it.
    double side = clockwise ? -1.0 : 1.0;
    if (r < 0.0)
        side = -side;
    const double nu = -dv / chord, nv = du / chord;
    return {a.u + 0.5 * du + side * h * nu, a.v + 0.5 * dv + side * h * nv, a.w};
}

} // namespace basso::gcode::detail
