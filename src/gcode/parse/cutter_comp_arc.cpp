// Cutter radius compensation of arcs, as LinuxCNC's convert_arc_comp1/2 and
// its arc_data_* functions compute them (program units, the plane's axes).
#include "cutter_comp.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace basso::gcode::detail {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double half_pi = pi / 2.0;
constexpr double corner_tolerance = 0.05; // TOLERANCE_CONCAVE_CORNER

// LinuxCNC's arc tolerances (interp_internal.hh), in program units.
double radius_tolerance(bool inches)
{
    return inches ? 0.00005 : 0.00005 * 25.4;
}

double spiral_tolerance(bool inches)
{
    return (inches ? 0.001 : 0.01) * 2.0 * std::sqrt(2.0);
}

std::string point_text(double x, double y)
{
    return "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
}

} // namespace

// arc_data_r / arc_data_ijk: the centre and turns of the programmed arc
// from `from` to `to`.
void CutterComp::centre_of(const CompArcWords& w, const CompPoint& from, const CompPoint& to,
                           double& cx, double& cy, int& turn) const
{
    turn = w.clockwise ? -w.turns : w.turns;
    if (w.r_form) {
        if (to.x == from.x && to.y == from.y)
            throw CompError("R-form arc with the same start and end point");
        const double abs_r = std::abs(w.r);
        const double mx = (to.x + from.x) / 2.0, my = (to.y + from.y) / 2.0;
        double half = std::hypot(mx - to.x, my - to.y);
        if (half - abs_r > radius_tolerance(m_inches))
            throw CompError("arc radius is shorter than half the distance between its ends");
        if (half / abs_r > 1.0 - 1e-12)
            half = abs_r;
        const bool right = (w.clockwise && w.r > 0.0) || (!w.clockwise && w.r < 0.0);
        const double theta =
            std::atan2(to.y - from.y, to.x - from.x) + (right ? -half_pi : half_pi);
        const double offset = abs_r * std::cos(std::asin(half / abs_r));
        cx = mx + offset * std::cos(theta);
        cy = my + offset * std::sin(theta);
        return;
    }
    cx = w.ij_absolute ? w.i : from.x + w.i;
    cy = w.ij_absolute ? w.j : from.y + w.j;
    const double r1 = std::hypot(cx - from.x, cy - from.y);
    const double r2 = std::hypot(cx - to.x, cy - to.y);
    if (r1 < radius_tolerance(m_inches) || r2 < radius_tolerance(m_inches))
        throw CompError("zero-radius arc: start " + point_text(from.x, from.y) + ", centre " +
                        point_text(cx, cy) + ", end " + point_text(to.x, to.y));
    const double abs_err = std::abs(r1 - r2);
    const double rel_err = abs_err / std::max(r1, r2);
    const double spiral = spiral_tolerance(m_inches);
    if (abs_err > spiral * 100.0 || (rel_err > 0.001 && abs_err > spiral))
        throw CompError("arc end point is not on the circle (radius " + std::to_string(r1) +
                        " at the start, " + std::to_string(r2) + " at the end)");
}

CompPoint CutterComp::arc(const CompArcWords& words, const CompPoint& current, const CompPoint& end,
                          const CompMove& call)
{
    return m_first ? arc_first(words, current, end, call) : arc_next(words, current, end, call);
}

// The entry arc: through the programmed end, tangent to the tool where it is.
CompPoint CutterComp::arc_first(const CompArcWords& w, const CompPoint& c, const CompPoint& p,
                                CompMove call)
{
    if (std::hypot(p.x - c.x, p.y - c.y) <= m_radius)
        throw CompError("the cutter compensation entry arc's radius is not larger than the tool "
                        "radius");
    const bool tool_inside_programmed =
        (m_side == CompSide::left && !w.clockwise) || (m_side == CompSide::right && w.clockwise);
    const double programmed_radius = w.r_form ? std::abs(w.r)
                                              : std::hypot((w.ij_absolute ? w.i : c.x + w.i) - c.x,
                                                           (w.ij_absolute ? w.j : c.y + w.j) - c.y);
    double cx = 0.0, cy = 0.0;
    int turn = 0;
    if (w.r_form && programmed_radius <= m_radius && tool_inside_programmed)
        throw CompError("the tool radius is not less than the arc's radius (cutter compensation)");
    centre_of(w, c, p, cx, cy, turn);
    if (!w.r_form && programmed_radius <= m_radius && tool_inside_programmed)
        throw CompError("the tool radius is not less than the arc's radius (cutter compensation)");
    const double gamma =
        inside(turn) ? std::atan2(cy - p.y, cx - p.x) : std::atan2(p.y - cy, p.x - cx);
    m_first = false;
    m_program = p;
    const CompPoint end{p.x + m_radius * std::cos(gamma), p.y + m_radius * std::sin(gamma), p.z};
    // The compensated arc's centre: on the line from its end through the
    // programmed centre, as far from its start as from its end.
    const double b_len = std::hypot(c.y - end.y, c.x - end.x) / 2.0;
    const double ab_angle = std::atan2(cy - end.y, cx - end.x);
    const double a_angle = std::atan2(c.y - end.y, c.x - end.x) - ab_angle;
    if (std::abs(std::cos(a_angle)) < 0.0001)
        throw CompError("the tool radius is not less than the arc's radius (cutter compensation)");
    const double c_len = b_len / std::cos(a_angle);
    cx = end.x + c_len * std::cos(ab_angle);
    cy = end.y + c_len * std::sin(ab_angle);
    if (std::abs(std::hypot(cx - end.x, cy - end.y) - std::hypot(cx - c.x, cy - c.y)) >
        spiral_tolerance(m_inches))
        throw CompError("cutter compensation could not make the entry arc");
    enqueue_arc(comp_find_turn(c.x, c.y, cx, cy, turn, end.x, end.y), end, cx, cy, turn, call);
    return end;
}

CompPoint CutterComp::arc_next(const CompArcWords& w, const CompPoint& c, const CompPoint& p,
                               CompMove call)
{
    const CompPoint op = m_program;
    double cx = 0.0, cy = 0.0;
    int turn = 0;
    centre_of(w, op, p, cx, cy, turn);
    const bool left = m_side == CompSide::left;
    const double arc_radius = std::hypot(cx - p.x, cy - p.y);
    double theta = std::atan2(c.y - op.y, c.x - op.x);
    theta = left ? theta - half_pi : theta + half_pi;
    double delta = std::atan2(cy - op.y, cx - op.x);
    const double alpha = w.clockwise ? delta + half_pi : delta - half_pi;
    double beta = left ? theta - alpha : alpha - theta;
    beta = beta > 1.5 * pi ? beta - 2.0 * pi : beta < -half_pi ? beta + 2.0 * pi : beta;
    double gamma = 0.0;
    if ((left && !w.clockwise) || (!left && w.clockwise)) { // cutting inside the arc
        gamma = std::atan2(cy - p.y, cx - p.x);
        if (arc_radius <= m_radius)
            throw CompError(
                "the tool radius is not less than the arc's radius (cutter compensation)");
    } else {
        gamma = std::atan2(p.y - cy, p.x - cx);
        delta += pi;
    }
    const CompPoint end{p.x + m_radius * std::cos(gamma), p.y + m_radius * std::sin(gamma), p.z};
    const double sweep = comp_find_turn(op.x, op.y, cx, cy, turn, p.x, p.y);
    if (beta < -corner_tolerance || beta > pi + corner_tolerance ||
        (std::abs(beta - pi) < corner_tolerance && !inside(turn))) {
        concave_arc(beta, theta, arc_radius, cx, cy, turn);
    } else if (beta > corner_tolerance) { // convex: an arc around the corner first
        const double mid_x = op.x + m_radius * std::cos(delta);
        const double mid_y = op.y + m_radius * std::sin(delta);
        dequeue();
        enqueue_arc(0.0, {mid_x, mid_y, c.z}, op.x, op.y, left ? -1 : 1, call);
        dequeue();
        set_endpoint(mid_x, mid_y);
    } else { // tangent
        dequeue();
        set_endpoint(c.x, c.y);
    }
    enqueue_arc(sweep, end, cx, cy, turn, call);
    m_program = p;
    return end;
}

// An arc after a concave corner: the queued move ends where the tool
// touches both it and the arc.
void CutterComp::concave_arc(double beta, double theta, double arc_radius, double centre_x,
                             double centre_y, int turn)
{
    const char* gouge = "arc move in a concave corner cannot be reached by the tool without "
                        "gouging (cutter compensation)";
    if (!front_is_arc()) { // line to arc
        const double toward = arc_radius * std::sin(beta - half_pi);
        double distance = 0.0, angle = 0.0;
        if (inside(turn)) {
            distance = arc_radius - m_radius;
            const double l = (toward + m_radius) / distance;
            if (l > 1.0 || l < -1.0)
                throw CompError(gouge);
            angle = turn > 0 ? theta + std::asin(l) : theta - std::asin(l);
        } else {
            distance = arc_radius + m_radius;
            const double l = (toward - m_radius) / distance;
            if (l > 1.0 || l < -1.0)
                throw CompError(gouge);
            angle = turn > 0 ? theta + pi - std::asin(l) : theta + pi + std::asin(l);
        }
        move_endpoint_and_flush(centre_x + distance * std::cos(angle),
                                centre_y + distance * std::sin(angle));
        return;
    }
    // arc to arc
    const CompMove prev = m_queue.front();
    const double old_radius = std::hypot(prev.cy - prev.end.y, prev.cx - prev.end.x);
    const double new_radius = inside(turn) ? arc_radius - m_radius : arc_radius + m_radius;
    const double centres = std::hypot(prev.cy - centre_y, prev.cx - centre_x);
    if (old_radius == 0.0 || centres == 0.0)
        throw CompError("arc to arc motion is invalid because the arcs have the same centre "
                        "(cutter compensation)");
    const double a = (old_radius * old_radius + centres * centres - new_radius * new_radius) /
                     (2.0 * old_radius * centres);
    if (a > 1.0 || a < -1.0)
        throw CompError("arc to arc motion makes a corner the compensated tool cannot fit in "
                        "without gouging");
    const double pullback = std::acos(a);
    const double cc_dir = std::atan2(centre_y - prev.cy, centre_x - prev.cx);
    const bool plus = inside(prev.turn) ? turn > 0 : turn <= 0;
    const double dir = plus ? cc_dir + pullback : cc_dir - pullback;
    move_endpoint_and_flush(prev.cx + old_radius * std::cos(dir),
                            prev.cy + old_radius * std::sin(dir));
}

} // namespace basso::gcode::detail
