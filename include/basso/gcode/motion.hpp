#pragma once
/// Motion: one canonical move of a parsed G-code program, in millimetres and
/// absolute machine coordinates (X east, Y north, Z up), whatever units and
/// distance modes the program used. The parser (parser.hpp) makes them; the
/// simulator sweeps them. Points and planes are the geometry kernel's
/// (core/geometry.hpp).
#include "basso/core/geometry.hpp"
#include "basso/core/linearize.hpp"

#include <vector>

namespace basso::gcode {

enum class MotionKind {
    rapid,  ///< G0: straight line at the machine's rapid rate
    feed,   ///< G1: straight line at the feed rate
    arc,    ///< G2/G3: circular or helical arc
    spline, ///< G5: cubic Bezier in XY, Z constant
    dwell   ///< G4: no motion, `dwell_s` seconds
};

struct Motion {
    MotionKind kind = MotionKind::rapid;
    Vec3 start;               ///< mm
    Vec3 end;                 ///< mm (equal to start for a dwell)
    double feed = 0.0;        ///< mm/min; > 0 for feed, arc and spline moves (G93 and G95
                              ///< feeds converted: length x F, F x rpm)
    bool spindle_on = false;  ///< M3/M4 active and S not 0
    double spindle_rpm = 0.0; ///< last S word (0 if none)
    int tool = 0;             ///< the tool in the spindle (M6, M61; before any: the first T)
    double tool_length = 0.0; ///< mm: the tool table's length of that tool; its tip is
                              ///< this far below start and end (which include G43's offset)
    int line = 0;             ///< 1-based line of the program text

    // Arcs (kind == arc)
    Plane plane = Plane::xy; ///< G17 / G18 / G19 (core/geometry.hpp)
    bool clockwise = false;  ///< G2
    Vec3 centre;             ///< mm; its coordinate along the plane's normal is unused
    int extra_turns = 0;     ///< full turns beyond the first (G2/G3 P word minus 1)

    // Splines (kind == spline): Bezier control points; start, control1, control2, end.
    Vec3 control1;
    Vec3 control2;

    double dwell_s = 0.0; ///< seconds (kind == dwell)
};

/// The arc of an arc motion in the kernel's terms (its sweep, points, length).
ArcCurve arc_curve(const Motion& arc) noexcept;
/// The Bezier curve of a spline motion.
Bezier spline_curve(const Motion& spline) noexcept;

/// Points along a motion, after its start up to and including its end, such
/// that the polyline start, p[0], p[1], ... stays within `tolerance_mm` of the
/// exact path (chord error; core/linearize.hpp). A straight move or dwell
/// gives just {end}. Never more than `max_points` points (the tolerance is
/// relaxed if needed).
std::vector<Vec3> linearize(const Motion& motion, double tolerance_mm,
                            std::size_t max_points = max_linearize_points);

/// Length of the path in mm: exact for lines and arcs (helical length),
/// within 1e-6 relative for splines; 0 for dwells.
double path_length(const Motion& motion);

} // namespace basso::gcode
