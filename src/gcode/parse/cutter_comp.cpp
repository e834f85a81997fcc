// Cutter radius compensation: the queue, G40/G41/G42 and straight moves, as
// LinuxCNC's interp_queue.cc and convert_straight_comp1/2 compute them.
#include "cutter_comp.hpp"

#include <cmath>

namespace basso::gcode::detail {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double half_pi = pi / 2.0;
// LinuxCNC's TOLERANCE_CONCAVE_CORNER: angles (radians) that decide between
// a concave corner, a straight continuation and a convex corner.
constexpr double corner_tolerance = 0.05;

} // namespace

double comp_find_turn(double x1, double y1, double cx, double cy, int turn, double x2, double y2)
{
    if (turn == 0)
        return 0.0;
    const double alpha = std::atan2(y1 - cy, x1 - cx);
    double beta = std::atan2(y2 - cy, x2 - cx);
    if (turn > 0) {
        if (beta <= alpha)
            beta += 2.0 * pi;
        return beta - alpha + (turn - 1) * 2.0 * pi;
    }
    double a = alpha;
    if (a <= beta)
        a += 2.0 * pi;
    return beta - a + (turn + 1) * 2.0 * pi;
}

void CutterComp::start(CompSide side, double radius)
{
    if (radius < 0.0) {
        radius = -radius;
        side = side == CompSide::left ? CompSide::right : CompSide::left;
    }
    m_side = side;
    m_radius = radius;
}

bool CutterComp::stop(const CompPoint& current)
{
    const bool made = active() && !m_first;
    if (made) {
        move_endpoint_and_flush(current.x, current.y);
        dequeue();
        m_arc_not_allowed = true;
    }
    m_side = CompSide::off;
    m_first = true;
    return made;
}

void CutterComp::flush(const CompPoint& current)
{
    move_endpoint_and_flush(current.x, current.y);
    dequeue();
}

void CutterComp::reset() noexcept
{
    m_side = CompSide::off;
    m_first = true;
}

void CutterComp::scale(double f)
{
    m_program = {m_program.x * f, m_program.y * f, m_program.z * f};
    m_radius *= f;
    for (CompMove& q : m_queue) {
        // As qc_scale does it: the endpoint once per queued call.
        m_endpoint[0] *= f;
        m_endpoint[1] *= f;
        if (q.kind == CompMove::Kind::other)
            continue;
        q.end = {q.end.x * f, q.end.y * f, q.end.z * f};
        if (q.kind == CompMove::Kind::arc) {
            q.cx *= f;
            q.cy *= f;
        }
    }
}

void CutterComp::other(const CompMove& call)
{
    (m_queue.empty() ? m_out : m_queue).push_back(call);
}

void CutterComp::set_endpoint(double x, double y) noexcept
{
    m_endpoint[0] = x;
    m_endpoint[1] = y;
    m_endpoint_valid = true;
}

void CutterComp::dequeue()
{
    m_endpoint_valid = false;
    for (CompMove& q : m_queue)
        m_out.push_back(q);
    m_queue.clear();
}

void CutterComp::enqueue_straight(bool rapid, double dx, double dy, const CompPoint& end,
                                  CompMove call)
{
    call.kind = rapid ? CompMove::Kind::traverse : CompMove::Kind::feed;
    call.dx = dx;
    call.dy = dy;
    call.end = end;
    m_queue.push_back(call);
}

void CutterComp::enqueue_arc(double sweep, const CompPoint& end, double cx, double cy, int turn,
                             CompMove call)
{
    call.kind = CompMove::Kind::arc;
    call.end = end;
    call.cx = cx;
    call.cy = cy;
    call.turn = turn;
    call.sweep = sweep;
    m_queue.push_back(call);
}

// The queued moves end at (x, y) instead; refused where that reverses a
// straight move or lengthens an arc (the tool would gouge).
void CutterComp::move_endpoint_and_flush(double x, double y)
{
    if (m_queue.empty())
        return;
    for (CompMove& q : m_queue) {
        if (q.kind == CompMove::Kind::other)
            continue;
        if (q.kind == CompMove::Kind::arc) {
            const double r1 = std::hypot(q.end.x - q.cx, q.end.y - q.cy);
            const double r2 = std::hypot(x - q.cx, y - q.cy);
            const double l2 =
                comp_find_turn(m_endpoint[0], m_endpoint[1], q.cx, q.cy, q.turn, x, y);
            if (std::abs(r1 - r2) > 0.01)
                throw CompError("cutter compensation made an arc whose radii differ (" +
                                std::to_string(r1) + ", " + std::to_string(r2) + ")");
            if (q.sweep != 0.0 && m_endpoint_valid &&
                std::abs(l2) > std::abs(q.sweep) + (m_inches ? 0.001 : 0.0254))
                throw CompError("arc move in a concave corner cannot be reached by the tool "
                                "without gouging (cutter compensation)");
        } else {
            const double dot = q.dx * (x - m_endpoint[0]) + q.dy * (y - m_endpoint[1]);
            if (m_endpoint_valid && dot < 0.0)
                throw CompError(std::string(q.kind == CompMove::Kind::feed ? "straight feed"
                                                                           : "straight traverse") +
                                " in a concave corner cannot be reached by the tool without "
                                "gouging (cutter compensation)");
        }
        q.end.x = x;
        q.end.y = y;
    }
    dequeue();
    set_endpoint(x, y);
}

CompPoint CutterComp::straight(bool rapid, const CompPoint& current, const CompPoint& end,
                               const CompMove& call)
{
    return m_first ? straight_first(rapid, current, end, call)
                   : straight_next(rapid, current, end, call);
}

// The entry move: tangent from the current point to the tool circle at the
// programmed end.
CompPoint CutterComp::straight_first(bool rapid, const CompPoint& c, const CompPoint& p,
                                     CompMove call)
{
    const double distance = std::hypot(p.x - c.x, p.y - c.y);
    if (distance <= m_radius)
        throw CompError("the cutter compensation entry move is not longer than the tool radius");
    const double alpha =
        std::atan2(p.y - c.y, p.x - c.x) + (m_side == CompSide::left ? half_pi : -half_pi);
    const CompPoint end{p.x + m_radius * std::cos(alpha), p.y + m_radius * std::sin(alpha), p.z};
    set_endpoint(c.x, c.y);
    enqueue_straight(rapid, std::cos(alpha), std::sin(alpha), end, call);
    m_first = false;
    m_program = p;
    return end;
}

CompPoint CutterComp::straight_next(bool rapid, const CompPoint& c, const CompPoint& p,
                                    CompMove call)
{
    const CompPoint op = m_program;
    CompPoint end{c.x, c.y, p.z};
    if (p.y == op.y && p.x == op.x) { // no motion in the plane
        enqueue_straight(rapid, p.x - op.x, p.y - op.y, end, call);
        m_program = p;
        return end;
    }
    const bool left = m_side == CompSide::left;
    double theta = std::atan2(c.y - op.y, c.x - op.x);
    double alpha = std::atan2(p.y - op.y, p.x - op.x);
    double beta = 0.0;
    if (left) {
        if (theta < alpha)
            theta += 2.0 * pi;
        beta = theta - alpha - half_pi;
    } else {
        if (alpha < theta)
            alpha += 2.0 * pi;
        beta = alpha - theta - half_pi;
    }
    const double gamma = left ? half_pi : -half_pi;
    end = {p.x + m_radius * std::cos(alpha + gamma), p.y + m_radius * std::sin(alpha + gamma), p.z};
    const double mid_x = op.x + m_radius * std::cos(alpha + gamma);
    const double mid_y = op.y + m_radius * std::sin(alpha + gamma);
    bool concave = beta < -corner_tolerance || beta > pi + corner_tolerance;
    // An "h": over the round part, then along the straight one; staying
    // outside is the reading LinuxCNC takes.
    if (!concave && beta > pi - corner_tolerance && front_is_arc()) {
        const int turn = m_queue.front().turn;
        concave = (!left && turn > 0) || (left && turn < 0);
    }
    if (!concave && beta > corner_tolerance) { // convex: around the corner
        move_endpoint_and_flush(c.x, c.y);
        if (rapid)
            enqueue_straight(true, 0.0, 0.0, {mid_x, mid_y, c.z}, call);
        else
            enqueue_arc(0.0, {mid_x, mid_y, c.z}, op.x, op.y, left ? -1 : 1, call);
        dequeue();
        set_endpoint(mid_x, mid_y);
    } else if (concave) {
        concave_line(beta, theta, gamma, c, p);
    } else { // straight on, or tangent
        dequeue();
        set_endpoint(c.x, c.y);
    }
    enqueue_straight(rapid, p.x - op.x, p.y - op.y, end, call);
    m_program = p;
    return end;
}

// A straight move after a concave corner: the queued move ends where the
// tool touches both.
void CutterComp::concave_line(double beta, double theta, double gamma, const CompPoint& c,
                              const CompPoint& p)
{
    const CompPoint op = m_program;
    if (!front_is_arc()) { // line to line
        const double half_corner = (beta + pi) / 2.0;
        if (half_corner == 0.0)
            throw CompError("a zero degree inside corner is invalid for cutter compensation");
        const double retreat = m_radius / std::tan(half_corner);
        move_endpoint_and_flush(c.x + retreat * std::cos(theta + gamma),
                                c.y + retreat * std::sin(theta + gamma));
        return;
    }
    // arc to line (the queued arc is the compensated one)
    const CompMove prev = m_queue.front();
    const double old_radius = std::hypot(prev.cy - prev.end.y, prev.cx - prev.end.x);
    const double base_dir = std::atan2(p.y - op.y, p.x - op.x);
    const double th = prev.turn > 0 ? base_dir + half_pi : base_dir - half_pi;
    const double phi = std::atan2(prev.cy - op.y, prev.cx - op.x);
    const bool in = inside(prev.turn);
    const double uncompensated = in ? old_radius + m_radius : old_radius - m_radius;
    const double d = uncompensated * std::cos(th - phi);
    const double l = (in ? d - m_radius : d + m_radius) / old_radius;
    if (l > 1.0 || l < -1.0)
        throw CompError("arc to straight motion makes a corner the compensated tool cannot fit "
                        "in without gouging");
    const bool plus = in ? prev.turn < 0 : prev.turn > 0;
    const double angle = (plus ? std::acos(l) : -std::acos(l)) + th + pi;
    move_endpoint_and_flush(prev.cx + old_radius * std::cos(angle),
                            prev.cy + old_radius * std::sin(angle));
}

bool CutterComp::inside(int turn) const noexcept
{
    return (m_side == CompSide::left && turn > 0) || (m_side == CompSide::right && turn < 0);
}

} // namespace basso::gcode::detail
