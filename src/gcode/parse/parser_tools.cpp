// G10 L1 / L10 / L11: the program writes the tool table, as LinuxCNC's
// convert_setup_tool does (lengths and diameters; X and Y tool offsets are
// not simulated).
#include "parser_block.hpp"

#include <cmath>

namespace basso::gcode::detail {

void Machine::set_tool_entry(Block& block, int l)
{
    const std::string name = "G10 L" + std::to_string(l);
    if (!block.has('P'))
        fail(name + " needs P (the tool number)");
    const double pv = block.take('P');
    // 0 (refused below) for a P an int cannot hold, before the conversion.
    const int number = pv > 0.5 && pv < 1e9 ? static_cast<int>(pv + 0.5) : 0;
    if (std::abs(number - pv) >= 0.0001 || number < 1)
        fail(name + " P must be a tool number, 1 or more (" + block.text('P') + ")");
    ToolTableEntry* tool = nullptr;
    for (ToolTableEntry& t : m_tools)
        if (t.number == number)
            tool = &t;
    if (!tool)
        fail(name + " P" + std::to_string(number) + ": tool " + std::to_string(number) +
             " is not in the tool table (--tool-table)");
    bool any = false;
    for (const char letter : {'X', 'Y', 'Z', 'A', 'B', 'C', 'R', 'Q', 'I', 'J'})
        any = any || block.has(letter);
    if (!any)
        fail(name + " without offsets has no effect");
    for (const char letter : {'X', 'Y'})
        if (block.has(letter))
            fail(name + " " + block.text(letter) +
                 ": tool offsets in X and Y are not supported (only Z, the length)");
    check_rotary(block);
    const double mm = m_inches ? 25.4 : 1.0;
    if (block.has('Z')) {
        const double z = block.take('Z');
        length(z);
        double set = z;
        if (l != 1) {
            // The current point's Z in the destination system without the
            // tool length offset (find_current_in_system_without_tlo): the
            // system in use for L10, G59.3 for L11 (G92 aside for L11).
            const double at = m_units_pos.z + m_g92.z + m_g5x.z + m_tlo.z;
            double tz = at - m_g5x.z - (m_g92_on ? m_g92_saved.z : 0.0);
            if (l == 11)
                tz = at - (*m_params)[5383] * machine_unit();
            set = tz - z;
        }
        tool->length_mm = set * mm;
    }
    if (block.has('R')) {
        const double r = block.take('R');
        length(r);
        tool->diameter_mm = 2.0 * r * mm;
    }
    if (block.has('Q')) {
        const double q = block.take('Q');
        if (!(q > -1e9 && q < 9.5))
            fail(q < 0 ? "Q number in G10 is not an integer (" + block.text('Q') + ")"
                       : "invalid tool orientation (" + block.text('Q') + ")");
        const int orientation = static_cast<int>(q + 0.5);
        if (std::abs(orientation - q) >= 0.0001)
            fail("Q number in G10 is not an integer (" + block.text('Q') + ")");
        if (orientation > 9)
            fail("invalid tool orientation (" + block.text('Q') + ")");
    }
    for (const char letter : {'I', 'J'}) // a lathe tool's front and back angles
        if (block.has(letter))
            block.take(letter);
}

} // namespace basso::gcode::detail
