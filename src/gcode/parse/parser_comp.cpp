// The Machine's side of cutter radius compensation (cutter_comp.hpp): G40
// G41 G42 G41.1 G42.1, the radius from D or the tool table, and the
// compensated moves turned into motions.
#include "parser_block.hpp"

#include <cmath>
#include <cstdlib>

namespace basso::gcode::detail {

void Machine::refuse_with_comp(const char* what) const
{
    if (m_comp.on())
        fail(std::string("cannot ") + what + " with cutter radius compensation on (G41/G42)");
}

CompPoint Machine::comp_point(const Vec3& u) const
{
    return m_plane == Plane::zx ? CompPoint{u.z, u.x, u.y} : CompPoint{u.x, u.y, u.z};
}

Vec3 Machine::program_point(const CompPoint& c) const
{
    return m_plane == Plane::zx ? Vec3{c.y, c.z, c.x} : Vec3{c.x, c.y, c.z};
}

Vec3 Machine::to_machine(const Vec3& u) const
{
    const double scale = m_inches ? 25.4 : 1.0;
    const Vec3 w = machine_units(u);
    const Vec3 p{w.x * scale, w.y * scale, w.z * scale};
    check_position(p);
    return p;
}

// G41 / G42: D is a tool number (the table's diameter, in machine units;
// D0 or none: the tool in the spindle); G41.1 / G42.1: D is the diameter.
double Machine::comp_radius(Block& block, int code) const
{
    const std::string name = code == 411 || code == 421 ? (code == 411 ? "G41.1" : "G42.1")
                                                        : (code == 410 ? "G41" : "G42");
    if (code == 411 || code == 421) {
        if (!block.has('D'))
            fail(name + " with no D word (the tool's diameter)");
        if (block.has('L')) { // a lathe tool's orientation, LinuxCNC's in G18 only
            const double l = block.take('L');
            if (m_plane != Plane::zx)
                fail(name + " with L word, but plane is not G18");
            if (l != 0.0 && l != 9.0)
                fail(name + " " + block.text('L') +
                     ": a lathe tool's orientation (1-8) is not simulated: basso simulates mills");
        }
        const double d = block.take('D');
        length(d);
        return d / 2.0;
    }
    int tool = m_spindle_tool;
    if (block.has('D')) {
        const double d = block.take('D');
        // 0, which differs from such a D and is refused below, for a D an
        // int cannot hold, before the conversion.
        const int number = std::abs(d) < 1e9 ? static_cast<int>(d + 0.5) : 0;
        if (std::abs(number - d) >= 0.0001)
            fail(name + " D must be a whole number, a tool number (" + block.text('D') + ")");
        if (number < 0)
            fail(name + " with a negative D (" + block.text('D') + ")");
        tool = number == 0 ? m_spindle_tool : number;
    }
    if (m_tools.empty()) {
        if (m_options && m_options->comp_diameter_mm > 0.0)
            return m_options->comp_diameter_mm / (m_inches ? 25.4 : 1.0) / 2.0;
        fail(name + " with tool radius 0: no tool table (--tool-table) gives the tool's diameter");
    }
    for (const ToolTableEntry& t : m_tools)
        if (t.number == tool && tool >= 0)
            return t.diameter_mm / (m_inches ? 25.4 : 1.0) / 2.0;
    if (tool != m_spindle_tool)
        fail(name + " D" + std::to_string(tool) + ": tool " + std::to_string(tool) +
             " is not in the tool table");
    return 0.0; // no tool in the spindle (or one the table lacks): LinuxCNC's radius 0
}

void Machine::cutter_compensation(Block& block, int code)
{
    m_comp.set_inches(m_inches);
    if (code == 400) {
        try {
            if (m_comp.stop(comp_point(m_units_pos)))
                m_units_pos = program_point(m_comp.programmed());
        } catch (const CompError& e) {
            fail(e.what());
        }
        emit_comp();
        return;
    }
    if (m_plane == Plane::yz)
        fail("cutter radius compensation is only possible in the XY and XZ planes (G17, G18)");
    if (m_comp.on())
        fail("cutter radius compensation is on already (G40 first)");
    const double radius = comp_radius(block, code);
    m_comp.start(code == 410 || code == 411 ? CompSide::left : CompSide::right, radius);
}

void Machine::comp_straight(const Motion& m, bool rapid)
{
    m_comp.set_inches(m_inches);
    CompMove call;
    call.motion = m;
    try {
        const CompPoint end =
            m_comp.straight(rapid, comp_point(m_units_pos), comp_point(m_target_units), call);
        m_units_pos = program_point(end);
    } catch (const CompError& e) {
        fail(e.what());
    }
    m_target_pending = false;
    emit_comp();
}

void Machine::comp_arc(Block& block, const Motion& m, const std::string& name)
{
    m_comp.set_inches(m_inches);
    CompArcWords w;
    w.clockwise = m.clockwise;
    const char* words = m_plane == Plane::zx ? "KI" : "IJ";
    if (block.has('R')) {
        if (block.has(words[0]) || block.has(words[1]))
            fail(name + " with both R and centre offsets");
        w.r_form = true;
        w.r = block.take('R');
        length(w.r);
    } else {
        if (!block.has(words[0]) && !block.has(words[1]))
            fail(name + " needs a centre (I J K) or a radius (R)");
        w.i = block.has(words[0]) ? block.take(words[0]) : 0.0;
        w.j = block.has(words[1]) ? block.take(words[1]) : 0.0;
        length(w.i);
        length(w.j);
        w.ij_absolute = !m_arc_incremental;
    }
    w.turns = m.extra_turns + 1;
    CompMove call;
    call.motion = m;
    try {
        const CompPoint end =
            m_comp.arc(w, comp_point(m_units_pos), comp_point(m_target_units), call);
        m_units_pos = program_point(end);
    } catch (const CompError& e) {
        fail(e.what());
    }
    m_target_pending = false;
    emit_comp();
}

void Machine::comp_stop()
{
    try {
        m_comp.flush(comp_point(m_units_pos));
    } catch (const CompError& e) {
        fail(e.what());
    }
    emit_comp();
}

void Machine::end_program()
{
    if (!m_finished)
        comp_stop();
    m_finished = true;
}

// The compensation's final calls as motions, in machine mm.
void Machine::emit_comp()
{
    std::vector<CompMove>& out = m_comp.out();
    for (const CompMove& q : out) {
        Motion m = q.motion;
        m.start = m.end = m_pos;
        if (q.kind == CompMove::Kind::other) {
            append(m);
            continue;
        }
        m.end = to_machine(program_point(q.end));
        if (q.kind == CompMove::Kind::arc) {
            m.kind = MotionKind::arc;
            m.plane = m_plane;
            m.clockwise = q.turn < 0;
            m.extra_turns = std::abs(q.turn) - 1;
            m.centre = to_machine(program_point({q.cx, q.cy, q.end.z}));
        } else {
            m.kind = q.kind == CompMove::Kind::traverse ? MotionKind::rapid : MotionKind::feed;
            if (m.end.x == m.start.x && m.end.y == m.start.y && m.end.z == m.start.z)
                continue; // no motion
        }
        if (m.kind != MotionKind::rapid && !(m.feed > 0.0))
            m.feed = 1e-9;
        append(m);
    }
    out.clear();
}

} // namespace basso::gcode::detail
