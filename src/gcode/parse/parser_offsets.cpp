// Coordinate systems, machine coordinates and tool length offsets, as
// LinuxCNC's interpreter keeps them: offsets in program units (converted when
// the units change), their parameters (#5161.., #5221..) in machine units.
#include "parser_block.hpp"

#include <algorithm>
#include <cmath>

namespace basso::gcode::detail {

namespace {

constexpr const char* axis_letters = "XYZ";

double& axis(Vec3& v, int i)
{
    return i == 0 ? v.x : i == 1 ? v.y : v.z;
}

double axis(const Vec3& v, int i)
{
    return i == 0 ? v.x : i == 1 ? v.y : v.z;
}

Vec3 operator+(const Vec3& a, const Vec3& b)
{
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}

Vec3 operator-(const Vec3& a, const Vec3& b)
{
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}

} // namespace

void Machine::attach(std::vector<double>& parameters, const InterpOptions& options)
{
    m_params = &parameters;
    m_options = &options;
    m_tools = options.tools;
    std::vector<double>& p = parameters;
    for (const auto& [index, value] : options.parameters)
        p[static_cast<std::size_t>(index)] = value;
    const double start_system = p[5220];
    m_system = start_system >= 1.0 && start_system < 10.0
                   ? std::min(9, static_cast<int>(start_system + 0.0001))
                   : 1;
    p[5220] = m_system;
    select_system(m_system);
    if (p[5210] != 0.0) { // a G92 offset the controller keeps
        const double k = machine_unit();
        m_g92 = m_g92_saved = {p[5211] * k, p[5212] * k, p[5213] * k};
        m_g92_on = true;
        m_units_pos = m_units_pos - m_g92;
    }
}

double Machine::machine_unit() const
{
    const double mm = m_options ? m_options->machine_unit_mm : 1.0;
    return mm / (m_inches ? 25.4 : 1.0);
}

void Machine::check_position(const Vec3& mm) const
{
    for (int i = 0; i < 3; ++i)
        if (!(std::abs(axis(mm, i)) <= max_coordinate_mm))
            fail(std::string("position out of range on ") + axis_letters[i]);
}

// Degrees counter-clockwise, as LinuxCNC's Interp::rotate.
void rotate(double& x, double& y, double degrees)
{
    if (degrees == 0.0)
        return;
    const double t = degrees * 3.14159265358979323846 / 180.0; // D2R's order of operations
    const double c = std::cos(t), s = std::sin(t);
    const double xx = x * c - y * s;
    y = x * s + y * c;
    x = xx;
}

Vec3 Machine::machine_units(const Vec3& u) const
{
    Vec3 w = u + m_g92;
    rotate(w.x, w.y, m_rotation);
    return w + m_g5x + m_tlo;
}

Vec3 Machine::program_units(const Vec3& w) const
{
    Vec3 u = w - m_g5x - m_tlo;
    rotate(u.x, u.y, -m_rotation);
    return u - m_g92;
}

// G54 .. G59.3: the position keeps its machine point and reads in the new
// system (find_current_in_system: G92 applies in both).
void Machine::select_system(int system)
{
    if (!m_params)
        return;
    std::vector<double>& p = *m_params;
    const std::size_t base = 5201 + 20 * static_cast<std::size_t>(system);
    const double k = machine_unit();
    const Vec3 machine = machine_units(m_units_pos);
    m_g5x = {p[base] * k, p[base + 1] * k, p[base + 2] * k};
    m_rotation = p[base + 9];
    m_units_pos = program_units(machine);
    m_system = system;
    p[5220] = system;
}

// G10 L2 P.. sets a system's offset, G10 L20 P.. sets it so that the current
// point reads the given coordinates; P0 is the system in use.
void Machine::set_g10(Block& block)
{
    if (!block.has('L'))
        fail("G10 needs L (L2 or L20: a coordinate system's offset)");
    const double l = block.take('L');
    if (l != 2.0 && l != 20.0) {
        if (l == 1.0 || l == 10.0 || l == 11.0)
            return set_tool_entry(block, static_cast<int>(l));
        fail("G10 with " + block.text('L') + ": L must be 1, 2, 10, 11 or 20");
    }
    if (!block.has('P'))
        fail("G10 L" + std::to_string(static_cast<int>(l)) + " needs P (the system, 0-9)");
    const double pv = block.take('P');
    // -1 (refused below) for a P an int cannot hold, before the conversion.
    const int p_int = pv > -0.5 && pv < 9.5 ? static_cast<int>(pv + (pv >= 0 ? 0.5 : -0.5)) : -1;
    if (std::abs(pv - p_int) > 0.0002 || p_int < 0 || p_int > 9)
        fail("G10 P must be a whole number from 0 to 9 (" + block.text('P') + ")");
    if (block.has('I') || block.has('J'))
        fail("I J words not allowed with G10 L2");
    for (const char rotary : {'A', 'B', 'C'})
        if (block.has(rotary) && block.take(rotary) != 0.0)
            fail(std::string("G10 with ") + rotary + ": basso simulates three axes (X Y Z)");
    const int system = p_int == 0 ? m_system : p_int;
    if (system == m_system)
        refuse_with_comp("change the active coordinate system (G10)");
    std::vector<double>& p = *m_params;
    const std::size_t base = 5201 + 20 * static_cast<std::size_t>(system);
    const double k = machine_unit();
    if (block.has('R')) {
        if (l == 20.0)
            fail("R not allowed in G10 L20");
        p[base + 9] = block.take('R'); // degrees, counter-clockwise about the system's origin
    }
    const double r = p[base + 9];
    const auto word = [&](int i, double fallback) {
        if (!block.has(axis_letters[i]))
            return fallback;
        const double v = block.take(axis_letters[i]);
        length(v); // range check
        return v;
    };
    if (l == 20.0) {
        // The current point in that system (find_current_in_system; L20
        // takes no R, so the rotation is the one it had), and the offset
        // that makes it read the words, in the system's unrotated frame
        // (convert_setup).
        Vec3 current = machine_units(m_units_pos) - m_tlo -
                       Vec3{p[base] * k, p[base + 1] * k, p[base + 2] * k};
        rotate(current.x, current.y, -r);
        current = current - m_g92;
        double old_x = current.x, old_y = current.y;
        double x = word(0, current.x), y = word(1, current.y);
        rotate(old_x, old_y, r);
        rotate(x, y, r);
        p[base] = (old_x + p[base] * k - x) / k;
        p[base + 1] = (old_y + p[base + 1] * k - y) / k;
        if (block.has('Z'))
            p[base + 2] = (current.z + p[base + 2] * k - word(2, 0.0)) / k;
    } else {
        for (int i = 0; i < 3; ++i)
            if (block.has(axis_letters[i]))
                p[base + static_cast<std::size_t>(i)] = word(i, 0.0) / k;
    }
    if (system == m_system) {
        // LinuxCNC turns the current point here without its G92 offset
        // (unlike find_current_in_system); rs274's moves follow from that.
        Vec3 c = m_units_pos;
        rotate(c.x, c.y, m_rotation);
        c = c + m_g5x;
        m_g5x = {p[base] * k, p[base + 1] * k, p[base + 2] * k};
        c = c - m_g5x;
        rotate(c.x, c.y, -r);
        m_rotation = r;
        m_units_pos = c;
    }
}

// G53: this block's X Y Z are machine coordinates.
void Machine::machine_move(Block& block)
{
    if (m_motion != 0 && m_motion != 10)
        fail("G53 needs G0 or G1");
    if (m_incremental)
        fail("G53 cannot be used in incremental distance mode (G91)");
    if (block.radius || block.theta)
        fail("polar coordinates (@ ^) cannot be used with G53");
    check_rotary(block);
    Vec3 w = machine_units(m_units_pos);
    for (int i = 0; i < 3; ++i)
        if (block.has(axis_letters[i])) {
            const double v = block.take(axis_letters[i]);
            length(v);
            axis(w, i) = v;
        }
    const Vec3 u = program_units(w);
    Motion m = base_motion(m_motion == 0 ? MotionKind::rapid : MotionKind::feed);
    m.end = to_machine(u);
    if (m_motion == 10)
        m.feed = motion_feed(m, block, "G53 G1");
    move_to(m, u);
}

// G28 / G30: a rapid to the block's point (if any), then to the stored
// machine position (#5161.. / #5181..) on the axes the block names, or on all.
void Machine::home(Block& block, bool g30)
{
    const std::string name = g30 ? "G30" : "G28";
    const bool any = block.has('X') || block.has('Y') || block.has('Z');
    const bool named[3] = {block.has('X'), block.has('Y'), block.has('Z')};
    Motion via = base_motion(MotionKind::rapid);
    via.end = target(block);
    if (via.end.x != via.start.x || via.end.y != via.start.y || via.end.z != via.start.z)
        push(via);
    else
        m_target_pending = false;
    const std::vector<double>& p = *m_params;
    const std::size_t base = g30 ? 5181 : 5161;
    const double k = machine_unit();
    // The stored point in program coordinates (find_relative), taken axis
    // by axis there, as LinuxCNC does in a rotated system too.
    const Vec3 stored = program_units({p[base] * k, p[base + 1] * k, p[base + 2] * k});
    Vec3 u = m_units_pos;
    for (int i = 0; i < 3; ++i)
        if (!any || named[i])
            axis(u, i) = axis(stored, i);
    Motion m = base_motion(MotionKind::rapid);
    m.end = to_machine(u);
    move_to(m, u);
}

// G28.1 / G30.1: the current machine position becomes the stored one.
void Machine::store_home(bool g30)
{
    std::vector<double>& p = *m_params;
    const std::size_t base = g30 ? 5181 : 5161;
    const double k = machine_unit();
    const Vec3 w = machine_units(m_units_pos);
    for (int i = 0; i < 3; ++i)
        p[base + static_cast<std::size_t>(i)] = axis(w, i) / k;
}

// G43 [H], G43.1 X Y Z, G43.2 H / X Y Z, G49. The machine point stays where
// it is: the position reads the change.
void Machine::tool_length(Block& block, int code)
{
    const auto table_length = [&](double h) {
        if (h < 0.0 || h != std::floor(h) || h > 1e9)
            fail("H must be a whole number >= 0 (" + block.text('H') + ")");
        const int tool = h == 0.0 ? m_tool : static_cast<int>(h);
        for (const ToolTableEntry& t : m_tools)
            if (t.number == tool)
                return t.length_mm / (m_inches ? 25.4 : 1.0);
        if (tool == 0 || m_tools.empty())
            return 0.0; // no tool table: the tools are measured, their offsets 0
        fail("G43 H" + std::to_string(tool) + ": tool " + std::to_string(tool) +
             " is not in the tool table (--tool-table)");
    };
    Vec3 tlo = m_tlo;
    if (code == 490) {
        tlo = {};
    } else if (code == 430) {
        tlo = {0.0, 0.0, table_length(block.has('H') ? block.take('H') : 0.0)};
    } else {
        const bool axes = block.has('X') || block.has('Y') || block.has('Z');
        if (code == 432 && block.has('H') && axes)
            fail("G43.2 with both H and axis words");
        if (code == 432 && block.has('H')) {
            tlo.z += table_length(block.take('H'));
        } else {
            if (!axes && code == 432)
                fail("G43.2 with no axis words and no H");
            for (int i = 0; i < 3; ++i)
                if (block.has(axis_letters[i])) {
                    const double v = block.take(axis_letters[i]);
                    length(v);
                    axis(tlo, i) = code == 431 ? v : axis(tlo, i) + v;
                }
        }
    }
    // The machine point stays: the change is turned into the system's frame.
    Vec3 change = m_tlo - tlo;
    rotate(change.x, change.y, -m_rotation);
    m_units_pos = m_units_pos + change;
    m_tlo = tlo;
}

} // namespace basso::gcode::detail
