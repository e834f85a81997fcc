#pragma once
/// Arcs at the boundary to text: re-fit an arc's centre after its end points
/// were rounded so the controller's own radius check passes. (Arcs and
/// splines a post cannot take become lines by the one lineariser,
/// core/linearize.hpp.)
#include "basso/core/geometry.hpp"

#include <cstdint>

namespace basso::gcode {

/// A centre written as offsets from the start (I J K), in quanta of the
/// offset words' decimals, in the plane's (u, v) order (basso::to_plane).
struct CentreFit {
    bool ok = false;
    std::int64_t qa = 0;
    std::int64_t qb = 0;
    double radius = 0.0;       ///< start radius with the written centre
    double radius_error = 0.0; ///< |end radius - start radius|
};

/// Finds offsets on the grids 10^-decimals_a / 10^-decimals_b, as close to
/// `centre` as possible, for which the written start and end (already
/// rounded; in plane coordinates, output units) have radii within
/// `tolerance` of each other and the arc keeps its sweep (radians, signed)
/// to within 0.01 rad. ok = false when no such centre exists (then write lines).
CentreFit fit_arc_centre(const PlaneCoords& start, const PlaneCoords& end,
                         const PlaneCoords& centre, double sweep, int decimals_a, int decimals_b,
                         double tolerance);

/// An R word for the rounded start and end: quanta of 10^-decimals, negative
/// for sweeps beyond 180 degrees; |R| at least half the chord so the
/// controller finds a centre. ok = false for a zero chord.
struct RadiusFit {
    bool ok = false;
    std::int64_t q = 0;
};
RadiusFit fit_arc_radius(const PlaneCoords& start, const PlaneCoords& end,
                         const PlaneCoords& centre, double sweep, int decimals);

} // namespace basso::gcode
