#include "parser_block.hpp"
#include "parser_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace basso::gcode::detail {

double Machine::length(double value) const
{
    const double mm = value * (m_inches ? 25.4 : 1.0);
    if (!(std::abs(mm) <= max_coordinate_mm))
        fail("value out of range (" + std::to_string(value) + ")");
    return mm;
}

// In program units first, as LinuxCNC keeps its position, so that G91 steps
// in inches and #5420.. read back exactly what it reads.
Vec3 Machine::target(Block& block) const
{
    // With compensated moves made, the words not given read the programmed
    // point (LinuxCNC's find_ends).
    Vec3 u = m_comp.middle() ? program_point(m_comp.programmed()) : m_units_pos;
    double* axes[3] = {&u.x, &u.y, &u.z};
    const char letters[3] = {'X', 'Y', 'Z'};
    for (int i = 0; i < 3; ++i) {
        if (!block.has(letters[i]))
            continue;
        const double v = block.take(letters[i]);
        length(v); // range check
        *axes[i] = m_incremental ? *axes[i] + v : v;
    }
    if (block.radius || block.theta)
        polar(block, u);
    check_rotary(block);
    m_target_units = u;
    m_target_pending = true;
    return to_machine(u);
}

// @ (radius) and ^ (angle, degrees) about the origin of the XY plane, as
// LinuxCNC's find_ends reads them.
void Machine::polar(const Block& block, Vec3& u) const
{
    if (m_plane != Plane::xy)
        fail("polar coordinates (@ ^) outside the XY plane (G17)");
    if (block.has('X') || block.has('Y'))
        fail("X or Y words with polar coordinates (@ ^)");
    const double cx = u.x, cy = u.y; // the current (or programmed) point: no X Y here
    const double degree = 3.14159265358979323846 / 180.0;
    double x = cx, y = cy;
    if (!m_incremental) {
        if (block.radius && block.theta) {
            x = *block.radius * std::cos(*block.theta * degree);
            y = *block.radius * std::sin(*block.theta * degree);
        } else if (block.radius) {
            if (cx == 0.0 && cy == 0.0)
                fail("polar radius (@) without an angle (^) at the origin");
            const double theta = std::atan2(cy, cx);
            x = *block.radius * std::cos(theta);
            y = *block.radius * std::sin(theta);
        } else {
            const double r = std::hypot(cy, cx);
            x = r * std::cos(*block.theta * degree);
            y = r * std::sin(*block.theta * degree);
        }
    } else {
        if (cx == 0.0 && cy == 0.0)
            fail("incremental (G91) polar coordinates (@ ^) at the origin");
        if (block.radius) {
            const double theta = std::atan2(y, x);
            const double r = std::hypot(y, x) + *block.radius;
            x = r * std::cos(theta);
            y = r * std::sin(theta);
        }
        if (block.theta) {
            const double theta = std::atan2(y, x) + *block.theta * degree;
            const double r = std::hypot(y, x);
            x = r * std::cos(theta);
            y = r * std::sin(theta);
        }
    }
    length(x);
    length(y);
    u.x = x;
    u.y = y;
}

// A B C: accepted where they do not move (the simulator has three axes).
void Machine::check_rotary(Block& block) const
{
    for (const char letter : {'A', 'B', 'C'}) {
        if (!block.has(letter))
            continue;
        if (block.take(letter) != 0.0)
            fail(block.text(letter) + " turns a rotary axis: basso simulates three axes (X Y Z)");
    }
}

// The feed rate of a move in mm/min: F (G94), F x length (G93: F is 1/minutes),
// F x rpm (G95: F per revolution).
double Machine::motion_feed(const Motion& m, const Block& block, const std::string& name) const
{
    if (m_feed_mode == 930) {
        if (!block.has('F'))
            fail(name + " in inverse time mode (G93) needs F on its line");
        if (!(m_feed_units > 0.0))
            fail(name + " in inverse time mode (G93) with F0");
        return std::max(path_length(m) * m_feed_units, 1e-9);
    }
    if (m_feed_mode == 950) {
        if (!(m_feed_units > 0.0))
            fail(name + " with no feed rate (F) set");
        if (!(m_rpm > 0.0))
            fail(name + " in feed per revolution mode (G95) with spindle speed 0: give S");
        return std::min(m_feed_units * (m_inches ? 25.4 : 1.0) * m_rpm, max_feed_mm_min);
    }
    if (!(m_feed > 0.0))
        fail(name + " with no feed rate (F) set");
    return m_feed;
}

Motion Machine::base_motion(MotionKind kind) const
{
    Motion m;
    m.kind = kind;
    m.start = m_pos;
    m.end = m_pos;
    m.feed = m_feed;
    m.spindle_on = (m_spindle == 3 || m_spindle == 4) && !(m_rpm_given && m_rpm == 0.0);
    m.spindle_rpm = m_rpm;
    m.tool = m_tool;
    m.tool_length = m_tool_length;
    m.line = m_line;
    m.plane = m_plane;
    return m;
}

void Machine::move_to(const Motion& m, const Vec3& u)
{
    m_target_units = u;
    m_target_pending = true;
    if (m.end.x == m.start.x && m.end.y == m.start.y && m.end.z == m.start.z) {
        m_units_pos = u;
        m_target_pending = false;
        return;
    }
    push(m);
}

void Machine::push(Motion motion)
{
    append(motion);
    const double scale = m_inches ? 25.4 : 1.0;
    m_units_pos = m_target_pending
                      ? m_target_units
                      : program_units({m_pos.x / scale, m_pos.y / scale, m_pos.z / scale});
    m_target_pending = false;
}

void Machine::append(const Motion& motion)
{
    m_pos = motion.end;
    m_highest_z = std::max(m_highest_z, m_pos.z);
    m_spline_chain = motion.kind == MotionKind::spline;
    if (m_spline_chain)
        m_spline_tangent = {motion.end.x - motion.control2.x, motion.end.y - motion.control2.y,
                            0.0};
    m_program.motions.push_back(motion);
}

void Machine::straight(Block& block, bool rapid)
{
    Motion m = base_motion(rapid ? MotionKind::rapid : MotionKind::feed);
    m.end = target(block);
    if (!rapid)
        m.feed = m_feed_mode == 940 && m_feed > 0.0 ? m_feed : motion_feed(m, block, "G1");
    m_comp.allow_arcs();
    if (m_comp.active())
        return comp_straight(m, rapid);
    if (m.end.x == m.start.x && m.end.y == m.start.y && m.end.z == m.start.z)
        return; // no motion
    push(m);
}

void Machine::arc(Block& block, bool clockwise)
{
    const std::string name = clockwise ? "G2" : "G3";
    if (m_comp.arc_not_allowed())
        fail("the move just after turning cutter compensation off (G40) must be straight, not "
             "an arc");
    if (m_feed_mode == 940 && !(m_feed > 0.0))
        fail(name + " with no feed rate (F) set");
    if (rotated() && m_plane != Plane::xy)
        fail(name + " in G18/G19 in a rotated coordinate system (G10 L2 R): the arc would "
                    "leave the XZ/YZ plane, and basso's arcs lie in XY, XZ or YZ");
    Motion m = base_motion(MotionKind::arc);
    m.clockwise = clockwise;
    m.end = target(block);
    if (m_comp.active()) {
        m.extra_turns = arc_turns(block, name) - 1;
        Motion chord = m; // G93: the programmed chord's length (the arc is not known yet)
        chord.kind = MotionKind::feed;
        m.feed = m_feed_mode == 940 && m_feed > 0.0 ? m_feed : motion_feed(chord, block, name);
        return comp_arc(block, m, name);
    }
    const PlaneCoords s = to_plane(m.start, m_plane), e = to_plane(m.end, m_plane);
    // The offset words of the plane's u and v axes (G17: I J, G18: K I, G19: J K).
    const char plane_words[3][2] = {{'I', 'J'}, {'K', 'I'}, {'J', 'K'}};
    const char* words = plane_words[static_cast<int>(m_plane)];
    const char other = static_cast<char>('I' + 'J' + 'K' - words[0] - words[1]);
    if (block.has(other))
        fail(std::string("word ") + other + " is not an offset in this plane (" + name + ")");
    PlaneCoords c;
    if (block.has('R')) {
        if (block.has(words[0]) || block.has(words[1]))
            fail(name + " with both R and centre offsets");
        try {
            c = centre_from_radius(s, e, length(block.take('R')), clockwise);
        } catch (const std::domain_error& error) {
            fail(error.what());
        }
    } else {
        if (!block.has(words[0]) && !block.has(words[1]))
            fail(name + " needs a centre (I J K) or a radius (R)");
        double ou = block.has(words[0]) ? length(block.take(words[0])) : 0.0;
        double ov = block.has(words[1]) ? length(block.take(words[1])) : 0.0;
        if (m_arc_incremental) { // an offset from the start, turned with the system (G17)
            rotate(ou, ov, m_rotation);
            c = {s.u + ou, s.v + ov, s.w};
        } else { // G90.1: I J K are a point in program coordinates
            const double scale = m_inches ? 25.4 : 1.0;
            const Vec3 w = machine_units(from_plane({ou / scale, ov / scale, 0.0}, m_plane));
            const PlaneCoords centre = to_plane({w.x * scale, w.y * scale, w.z * scale}, m_plane);
            c = {centre.u, centre.v, s.w};
        }
        const double r0 = std::hypot(s.u - c.u, s.v - c.v);
        const double r1 = std::hypot(e.u - c.u, e.v - c.v);
        if (r0 < 1e-6)
            fail("zero-radius arc (" + name + " centre is its start)");
        if (std::abs(r1 - r0) > std::max(0.01, 1e-3 * r0))
            fail(name + " end point is not on the circle (radius " + std::to_string(r0) +
                 " at the start, " + std::to_string(r1) + " at the end)");
    }
    m.centre = from_plane(c, m_plane);
    m.extra_turns = arc_turns(block, name) - 1;
    m.feed = m_feed_mode == 940 && m_feed > 0.0 ? m_feed : motion_feed(m, block, name);
    push(m);
}

int Machine::arc_turns(Block& block, const std::string& name) const
{
    if (!block.has('P'))
        return 1;
    const double p = block.take('P');
    if (p < 1.0 || p > max_arc_turns || p != std::floor(p))
        fail(name + " P (turns) must be a whole number from 1 to " + std::to_string(max_arc_turns));
    return static_cast<int>(p);
}

void Machine::spline(Block& block)
{
    refuse_with_comp("make a spline (G5)");
    if (m_plane != Plane::xy)
        fail("G5 is only allowed in the XY plane (G17)");
    if (block.has('Z'))
        fail("G5 with a Z word (splines move in XY only)");
    if (!block.has('P') || !block.has('Q'))
        fail("G5 needs both P and Q");
    if (block.has('I') != block.has('J'))
        fail("G5 needs both I and J, or neither");
    Motion m = base_motion(MotionKind::spline);
    m.end = target(block);
    if (block.has('I')) {
        double i = length(block.take('I'));
        double j = length(block.take('J'));
        rotate(i, j, m_rotation); // offsets turn with the system
        m.control1 = {m.start.x + i, m.start.y + j, m.start.z};
    } else {
        if (!m_spline_chain)
            fail("G5 without I J must follow another G5");
        m.control1 = {m.start.x + m_spline_tangent.x, m.start.y + m_spline_tangent.y, m.start.z};
    }
    double p = length(block.take('P'));
    double q = length(block.take('Q'));
    rotate(p, q, m_rotation);
    m.control2 = {m.end.x + p, m.end.y + q, m.end.z};
    m.feed = motion_feed(m, block, "G5");
    push(m);
}

void Machine::dwell(Block& block)
{
    if (!block.has('P'))
        fail("G4 needs P (seconds)");
    const double seconds = block.take('P');
    if (seconds < 0.0 || seconds > max_dwell_s)
        fail("dwell out of range (" + block.text('P') + ")");
    Motion m = base_motion(MotionKind::dwell);
    m.dwell_s = seconds;
    m_spline_chain = false;
    if (m_comp.queued()) { // behind the compensated moves that wait for their ends
        CompMove call;
        call.motion = m;
        m_comp.other(call);
        return;
    }
    m_program.motions.push_back(m);
}

// G53 and G28 name machine positions the program does not define; the one
// safe reading is "up, out of the way" (what CAM posts use them for).
void Machine::machine_retract(Block& block, bool home)
{
    const std::string name = home ? "G28" : "G53";
    if (!home && m_motion != 0 && m_motion != 10)
        fail("G53 needs G0 or G1");
    if (!home && (block.has('X') || block.has('Y')))
        fail("G53 with X or Y: machine coordinates are unknown to the simulator");
    if (home && block.has_axis()) {
        Motion via = base_motion(MotionKind::rapid);
        via.end = target(block); // G28's intermediate point
        if (via.end.x != via.start.x || via.end.y != via.start.y || via.end.z != via.start.z)
            push(via);
    }
    if (block.has('Z'))
        block.take('Z');
    m_target_pending = false;
    Motion up = base_motion(MotionKind::rapid);
    up.end.z = std::max({m_highest_z, m_pos.z, 0.0});
    m_program.machine_moves.push_back(m_line);
    if (up.end.z != up.start.z)
        push(up);
}

// G92 X.. makes the current point read X..; G92.1 and G92.2 drop the offset
// (G92.1 also its parameters), G92.3 applies the parameters again. As LinuxCNC
// keeps it: in program units, converted when the units change.
void Machine::set_g92(Block& block, int code)
{
    Vec3 machine{m_units_pos.x + m_g92.x, m_units_pos.y + m_g92.y, m_units_pos.z + m_g92.z};
    if (code == 920) {
        if (!block.has_axis())
            fail("G92 with no axis words");
        double* offsets[3] = {&m_g92.x, &m_g92.y, &m_g92.z};
        const double at[3] = {machine.x, machine.y, machine.z};
        const char letters[3] = {'X', 'Y', 'Z'};
        for (int i = 0; i < 3; ++i)
            if (block.has(letters[i])) {
                const double v = block.take(letters[i]);
                length(v); // range check
                *offsets[i] = at[i] - v;
            }
        m_g92_saved = m_g92;
        m_g92_on = true;
    } else if (code == 923) {
        m_g92 = m_g92_saved;
        m_g92_on = true;
    } else {
        m_g92 = {};
        if (code == 921)
            m_g92_saved = {};
        m_g92_on = false;
    }
    m_units_pos = {machine.x - m_g92.x, machine.y - m_g92.y, machine.z - m_g92.z};
}

} // namespace basso::gcode::detail
