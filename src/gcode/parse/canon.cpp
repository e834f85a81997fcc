// Canonical calls as text, in rs274 -g's style (interp.hpp).
#include "basso/gcode/interp.hpp"

#include <cstdio>

namespace basso::gcode {

namespace {

void append(std::string& out, int line, const char* name, std::initializer_list<double> args)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%5d %s(", line, name);
    out += buffer;
    bool first = true;
    for (const double a : args) {
        std::snprintf(buffer, sizeof buffer, first ? "%.4f" : ", %.4f", a == 0.0 ? 0.0 : a);
        out += buffer;
        first = false;
    }
    out += ")\n";
}

// rs274's (first, second, axis) coordinates of a point in an arc's plane.
void plane_axes(const Vec3& p, Plane plane, double& first, double& second, double& axis)
{
    switch (plane) {
    case Plane::zx:
        first = p.z, second = p.x, axis = p.y;
        break;
    case Plane::yz:
        first = p.y, second = p.z, axis = p.x;
        break;
    default:
        first = p.x, second = p.y, axis = p.z;
        break;
    }
}

} // namespace

std::string canonical_text(const Program& program)
{
    std::string out;
    for (const Motion& m : program.motions) {
        switch (m.kind) {
        case MotionKind::rapid:
            append(out, m.line, "STRAIGHT_TRAVERSE", {m.end.x, m.end.y, m.end.z});
            break;
        case MotionKind::feed:
            append(out, m.line, "STRAIGHT_FEED", {m.end.x, m.end.y, m.end.z});
            break;
        case MotionKind::arc: {
            double e1, e2, ea, c1, c2, ca;
            plane_axes(m.end, m.plane, e1, e2, ea);
            plane_axes(m.centre, m.plane, c1, c2, ca);
            const double turns = (m.clockwise ? -1.0 : 1.0) * (m.extra_turns + 1);
            append(out, m.line, "ARC_FEED", {e1, e2, c1, c2, turns, ea});
            break;
        }
        case MotionKind::spline:
            append(out, m.line, "SPLINE_FEED",
                   {m.end.x, m.end.y, m.end.z, m.control1.x, m.control1.y, m.control2.x,
                    m.control2.y});
            break;
        case MotionKind::dwell:
            append(out, m.line, "DWELL", {m.dwell_s});
            break;
        }
    }
    return out;
}

} // namespace basso::gcode
