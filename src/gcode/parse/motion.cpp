#include "basso/gcode/motion.hpp"

namespace basso::gcode {

ArcCurve arc_curve(const Motion& m) noexcept
{
    return {m.start,
            m.end,
            m.centre,
            m.plane,
            m.clockwise ? ArcDirection::clockwise : ArcDirection::counterclockwise,
            m.extra_turns};
}

Bezier spline_curve(const Motion& m) noexcept
{
    return {m.start, m.control1, m.control2, m.end};
}

std::vector<Vec3> linearize(const Motion& m, double tolerance_mm, std::size_t max_points)
{
    std::vector<Vec3> out;
    if (m.kind == MotionKind::arc)
        basso::linearize(arc_curve(m), tolerance_mm, out, max_points);
    else if (m.kind == MotionKind::spline)
        basso::linearize(spline_curve(m), tolerance_mm, out, max_points);
    else
        out.push_back(m.end);
    return out;
}

double path_length(const Motion& m)
{
    switch (m.kind) {
    case MotionKind::dwell:
        return 0.0;
    case MotionKind::arc:
        return basso::path_length(arc_curve(m));
    case MotionKind::spline:
        return basso::path_length(spline_curve(m));
    default:
        return distance(m.start, m.end);
    }
}

} // namespace basso::gcode
