#pragma once
// Internal to the parser: arc centres from an R word.
#include "basso/gcode/motion.hpp"

namespace basso::gcode::detail {

/// Centre (in plane coordinates, w that of a) of the arc of signed radius r
/// from a to b (plane coordinates, core/geometry.hpp). Throws
/// std::domain_error with a message when there is no such arc (zero radius,
/// equal ends, radius shorter than half the chord by more than the tolerance).
PlaneCoords centre_from_radius(const PlaneCoords& a, const PlaneCoords& b, double r,
                               bool clockwise);

} // namespace basso::gcode::detail
