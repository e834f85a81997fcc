// Coordinate systems, machine coordinates and tool length offsets, as
// LinuxCNC's interpreter keeps them: offsets in program units (converted when
// the units change), their parameters (#5161.., #5221..) in machine units.
#include "parser_block.hpp"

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

const char* system_name(int system)
{
    static const char* const names[] = {"G54", "G55",   "G56",   "G57",  "G58",
                                        "G59", "G59.1", "G59.2", "G59.3"};
    return names[system - 1];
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
    const int system = static_cast<int>(p[5220] + 0.0001);
    m_system = system >= 1 && system <= 9 ? system : 1;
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

Vec3 Machine::offsets() const
{
    return m_g5x + m_g92 + m_tlo;
}

// G54 .. G59.3: the position keeps its machine point and reads in the new system.
void Machine::select_system(int system)
{
    if (!m_params)
        return;
    std::vector<double>& p = *m_params;
    const std::size_t base = 5201 + 20 * static_cast<std::size_t>(system);
    if (p[base + 9] != 0.0)
        fail(std::string(system_name(system)) + " is rotated (#" + std::to_string(base + 9) +
             "): rotated coordinate systems are not supported");
    const double k = machine_unit();
    const Vec3 g5x{p[base] * k, p[base + 1] * k, p[base + 2] * k};
    m_units_pos = m_units_pos + m_g5x - g5x;
    m_g5x = g5x;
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
    const int p_int = static_cast<int>(pv + (pv >= 0 ? 0.5 : -0.5));
    if (std::abs(pv - p_int) > 0.0002 || p_int < 0 || p_int > 9)
        fail("G10 P must be a whole number from 0 to 9 (" + block.text('P') + ")");
    if (block.has('I') || block.has('J'))
        fail("I J words not allowed with G10 L2");
    if (block.has('R')) {
        if (block.take('R') != 0.0)
            fail("G10 R (a rotated coordinate system) is not supported");
    }
    for (const char rotary : {'A', 'B', 'C'})
        if (block.has(rotary) && block.take(rotary) != 0.0)
            fail(std::string("G10 with ") + rotary + ": basso simulates three axes (X Y Z)");
    const int system = p_int == 0 ? m_system : p_int;
    if (system == m_system)
        refuse_with_comp("change the active coordinate system (G10)");
    std::vector<double>& p = *m_params;
    const std::size_t base = 5201 + 20 * static_cast<std::size_t>(system);
    const double k = machine_unit();
    // The current point in that system, G92 aside (rs274 2.9.0's
    // find_current_in_system), so that after L20 the point reads the words.
    const Vec3 current = m_units_pos + m_g5x - Vec3{p[base] * k, p[base + 1] * k, p[base + 2] * k};
    for (int i = 0; i < 3; ++i) {
        if (!block.has(axis_letters[i]))
            continue;
        const double v = block.take(axis_letters[i]);
        length(v); // range check
        const double old = p[base + static_cast<std::size_t>(i)] * k;
        const double offset = l == 20.0 ? axis(current, i) + old - v : v;
        p[base + static_cast<std::size_t>(i)] = offset / k;
    }
    if (system == m_system)
        select_system(system);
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
    Vec3 u = m_units_pos;
    const Vec3 off = offsets();
    for (int i = 0; i < 3; ++i)
        if (block.has(axis_letters[i])) {
            const double v = block.take(axis_letters[i]);
            length(v);
            axis(u, i) = v - axis(off, i);
        }
    const double scale = m_inches ? 25.4 : 1.0;
    const Vec3 w = u + off;
    Motion m = base_motion(m_motion == 0 ? MotionKind::rapid : MotionKind::feed);
    m.end = {w.x * scale, w.y * scale, w.z * scale};
    check_position(m.end);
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
    const Vec3 off = offsets();
    Vec3 u = m_units_pos;
    for (int i = 0; i < 3; ++i)
        if (!any || named[i])
            axis(u, i) = p[base + static_cast<std::size_t>(i)] * k - axis(off, i);
    const double scale = m_inches ? 25.4 : 1.0;
    const Vec3 w = u + off;
    Motion m = base_motion(MotionKind::rapid);
    m.end = {w.x * scale, w.y * scale, w.z * scale};
    check_position(m.end);
    move_to(m, u);
}

// G28.1 / G30.1: the current machine position becomes the stored one.
void Machine::store_home(bool g30)
{
    std::vector<double>& p = *m_params;
    const std::size_t base = g30 ? 5181 : 5161;
    const double k = machine_unit();
    const Vec3 w = m_units_pos + offsets();
    for (int i = 0; i < 3; ++i)
        p[base + static_cast<std::size_t>(i)] = axis(w, i) / k;
}

// G43 [H], G43.1 X Y Z, G43.2 H / X Y Z, G49. The machine point stays where
// it is: the position reads the change.
void Machine::tool_length(Block& block, int code)
{
    const auto table_length = [&](double h) {
        if (h < 0.0 || h != std::floor(h))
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
    m_units_pos = m_units_pos + m_tlo - tlo;
    m_tlo = tlo;
}

} // namespace basso::gcode::detail
