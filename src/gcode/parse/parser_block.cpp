#include "parser_block.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace basso::gcode::detail {

namespace {

// Modal groups (RS274/NGC): two codes of one group in a block are an error.
int g_group(int code)
{
    switch (code) {
    case 0:
    case 10:
    case 20:
    case 30:
    case 50:
    case 730:
    case 740:
    case 800:
    case 810:
    case 820:
    case 830:
    case 840:
    case 850:
    case 860:
    case 870:
    case 880:
    case 890:
        return 1; // motion
    case 40:
    case 100:
    case 280:
    case 281:
    case 300:
    case 301:
    case 530:
    case 920:
    case 921:
    case 922:
    case 923:
        return 0; // non-modal
    case 170:
    case 180:
    case 190:
        return 2;
    case 200:
    case 210:
        return 6;
    case 900:
    case 910:
        return 3;
    case 901:
    case 911:
        return 4;
    case 400:
    case 410:
    case 411:
    case 420:
    case 421:
        return 7;
    case 430:
    case 431:
    case 432:
    case 490:
        return 8;
    case 540:
    case 550:
    case 560:
    case 570:
    case 580:
    case 590:
    case 591:
    case 592:
    case 593:
        return 12;
    case 610:
    case 611:
    case 640:
        return 13;
    case 930:
    case 940:
    case 950:
        return 5;
    case 980:
    case 990:
        return 10;
    default:
        return -1;
    }
}

int m_group(int code)
{
    switch (code) {
    case 0:
    case 1:
    case 2:
    case 30:
        return 4;
    case 3:
    case 4:
    case 5:
        return 7;
    case 6:
    case 61:
        return 6;
    case 48:
    case 49:
    case 50:
    case 51:
    case 52:
    case 53:
        return 9;
    case 60:
        return 4;
    case 7:
    case 8:
    case 9:
        return 8;
    default:
        return -1;
    }
}

} // namespace

double Block::take(char letter)
{
    used[letter - 'A'] = true;
    return *values[letter - 'A'];
}

bool Block::has_g(int code) const
{
    return std::find(g_codes.begin(), g_codes.end(), code) != g_codes.end();
}

bool Block::has_m(int code) const
{
    return std::find(m_codes.begin(), m_codes.end(), code) != m_codes.end();
}

void Machine::fail(const std::string& problem) const
{
    throw InputError(*m_source, line_label(m_line), problem);
}

void Machine::check_g(int code, const std::string& text) const
{
    if (g_group(code) < 0)
        fail("unsupported word " + text);
}

Block Machine::collect(const std::vector<Word>& words, int line_number) const
{
    Block block;
    block.line = line_number;
    std::vector<int> g_groups, m_groups;
    for (const Word& word : words) {
        const char letter = word.letter;
        if (letter == 'G' || letter == 'M') {
            const double scaled = word.value * (letter == 'G' ? 10.0 : 1.0);
            const double rounded = std::round(scaled);
            const bool whole =
                word.value >= 0.0 && scaled < 10000.0 && std::abs(scaled - rounded) < 1e-6;
            const int code = whole ? static_cast<int>(rounded) : -1;
            const int group = letter == 'G' ? g_group(code) : m_group(code);
            if (group < 0)
                fail("unsupported word " + word.text);
            auto& groups = letter == 'G' ? g_groups : m_groups;
            // G80 beside a motion code ("G00G21G17G90G40G49G80", as Vectric and
            // Mach3 headers write it) only says "no canned cycle".
            const bool seen = std::find(groups.begin(), groups.end(), group) != groups.end();
            if (letter == 'G' && group == 1 && seen && (code == 800 || block.has_g(800))) {
                if (code != 800)
                    std::replace(block.g_codes.begin(), block.g_codes.end(), 800, code);
                continue;
            }
            if (seen && group != 0)
                fail("two words of one modal group in a block (" + word.text + ")");
            groups.push_back(group);
            (letter == 'G' ? block.g_codes : block.m_codes).push_back(code);
            continue;
        }
        if (letter == '@' || letter == '^') { // polar radius and angle
            auto& polar = letter == '@' ? block.radius : block.theta;
            if (polar)
                fail(std::string("word ") + letter + " appears twice in the block");
            polar = word.value;
            (letter == '@' ? block.radius_word : block.theta_word) = &word;
            continue;
        }
        static const std::string value_letters = "ABCDFHIJKLPQRSTXYZ";
        if (value_letters.find(letter) == std::string::npos)
            fail("unsupported word " + word.text);
        auto& slot = block.values[letter - 'A'];
        if (slot)
            fail(std::string("word ") + letter + " appears twice in the block");
        slot = word.value;
        block.words[letter - 'A'] = &word;
    }
    return block;
}

void Machine::execute(const std::vector<Word>& words, int line_number)
{
    m_line = line_number;
    m_target_pending = false;
    Block block = collect(words, line_number);
    apply_settings(block);
    apply_m_codes(block);
    run_motion(block);
    check_unused(block);
    for (const int stop : {0, 1, 2, 30, 60})
        if (block.has_m(stop))
            comp_stop(); // LinuxCNC's convert_stop: the queued moves go out
    if (block.has_m(2) || block.has_m(30)) {
        m_comp.reset();
        m_finished = true;
    }
}

// Everything that changes state but does not move, in RS274/NGC order
// (units first, so that F is read in the units of its own block).
void Machine::apply_settings(Block& block)
{
    if (block.has_g(200) || block.has_g(210)) {
        const bool inches = block.has_g(200);
        if (inches != m_inches) { // LinuxCNC converts its position and offsets
            const double f = inches ? 1.0 / 25.4 : 25.4;
            for (Vec3* v : {&m_units_pos, &m_g92, &m_g92_saved, &m_g5x, &m_tlo})
                *v = {v->x * f, v->y * f, v->z * f};
            m_feed_units *= f;
            m_comp.scale(f);
        }
        m_inches = inches;
        m_program.uses_inches = m_program.uses_inches || m_inches;
    }
    for (const int code : block.g_codes)
        if (code == 930 || code == 940 || code == 950) {
            m_feed_mode = code; // LinuxCNC forgets the feed rate in G94 and G95
            if (code != 930)
                m_feed = m_feed_units = 0.0;
        }
    if (block.has('F')) {
        const double written = block.take('F');
        const double feed = written * (m_inches ? 25.4 : 1.0);
        if (feed < 0.0 || (m_feed_mode == 940 && !(feed > 0.0)))
            fail("feed rate must be > 0 (" + block.text('F') + ")");
        if (feed > max_feed_mm_min)
            fail("feed rate out of range (" + block.text('F') + ")");
        m_feed = feed;
        m_feed_units = written;
    }
    if (block.has('S')) {
        const double rpm = block.take('S');
        if (rpm < 0.0 || rpm > 1e7)
            fail("spindle speed out of range (" + block.text('S') + ")");
        m_rpm = rpm;
        m_rpm_given = true;
    }
    if (block.has('T')) {
        const double tool = block.take('T');
        if (tool < 0.0 || tool > 1e6 || tool != std::floor(tool))
            fail("tool number must be a whole number >= 0 (" + block.text('T') + ")");
        m_next_tool = static_cast<int>(tool);
        if (m_program.tool_changes == 0)
            m_tool = m_next_tool; // a program's first T selects the tool in the spindle
    }
    for (const int code : block.g_codes) {
        const bool plane_code = code == 170 || code == 180 || code == 190;
        const Plane plane = code == 170 ? Plane::xy : code == 180 ? Plane::zx : Plane::yz;
        if (plane_code && plane != m_plane)
            refuse_with_comp("change planes");
        if (code == 980 || code == 990)
            refuse_with_comp("change the retract mode (G98/G99)");
        if (code == 610 || code == 611 || code == 640)
            refuse_with_comp("change the path control mode (G61/G64)");
        switch (code) {
        case 170:
            m_plane = Plane::xy;
            break;
        case 180:
            m_plane = Plane::zx;
            break;
        case 190:
            m_plane = Plane::yz;
            break;
        case 900:
            m_incremental = false;
            break;
        case 910:
            m_incremental = true;
            break;
        case 901:
            m_arc_incremental = false;
            break;
        case 980:
        case 990:
            m_retract_r_plane = code == 990;
            break;
        case 911:
            m_arc_incremental = true;
            break;
        case 640: // blending tolerances: the simulator follows the exact path
            if (block.has('P'))
                block.take('P');
            if (block.has('Q'))
                block.take('Q');
            break;
        default:
            break;
        }
    }
}

void Machine::apply_m_codes(Block& block)
{
    for (const int code : block.m_codes) {
        if (code == 6 || code == 61) {
            if (code == 61) {
                if (!block.has('Q'))
                    fail("M61 needs Q (the tool in the spindle)");
                const double q = block.take('Q');
                if (q < 0.0 || q > 1e6 || q != std::floor(q))
                    fail("M61 Q must be a whole number >= 0 (" + block.text('Q') + ")");
                m_tool = static_cast<int>(q);
            } else {
                refuse_with_comp("change tools (M6)");
                m_tool = m_next_tool;
                ++m_program.tool_changes;
            }
            m_spindle_tool = m_tool;
            m_tool_length = 0.0;
            for (const ToolTableEntry& t : m_tools)
                if (t.number == m_tool)
                    m_tool_length = t.length_mm;
            m_program.tool_switches.push_back({m_line, m_tool});
        } else if (code == 3 || code == 4 || code == 5) {
            m_spindle = code;
        } else if (code >= 48 && code <= 53) {
            refuse_with_comp("switch the overrides (M48-M53)");
            if (block.has('P'))
                block.take('P'); // override switches: the simulator ignores them
        }
    }
    for (const int code : block.g_codes) // after M6 and the plane, before G43 (LinuxCNC's order)
        if (g_group(code) == 7)
            cutter_compensation(block, code);
    for (const int code : block.g_codes) { // after M6, so that G43 alone takes the new tool
        if (g_group(code) == 8 || g_group(code) == 12)
            refuse_with_comp(g_group(code) == 8 ? "change the tool length offset"
                                                : "change coordinate systems");
        if (code == 430 || code == 431 || code == 432 || code == 490)
            tool_length(block, code);
        else if (code >= 540 && code <= 593 && g_group(code) == 12)
            select_system(code < 590 ? (code - 540) / 10 + 1 : code == 590 ? 6 : code - 584);
    }
}

void Machine::run_motion(Block& block)
{
    if (block.has_g(40))
        dwell(block); // before the motion of its block, as LinuxCNC orders them
    const int previous = m_motion;
    int motion = m_motion;
    bool explicit_motion = false;
    for (const int code : block.g_codes)
        if (g_group(code) == 1) {
            motion = m_motion = code == 800 ? -1 : code;
            explicit_motion = true;
        }
    if (block.has_g(100))
        return set_g10(block);
    if (block.has_g(431) || (block.has_g(432) && !block.has('H')))
        return; // the axis words were the tool length offset
    for (const int code : {920, 921, 922, 923})
        if (block.has_g(code)) {
            refuse_with_comp("change the axis offsets (G92)");
            return set_g92(block, code);
        }
    if (block.has_g(281) || block.has_g(301)) {
        refuse_with_comp("set a reference point (G28.1/G30.1)");
        return store_home(block.has_g(301));
    }
    if (block.has_g(280) || block.has_g(300))
        refuse_with_comp("use G28 or G30");
    if (block.has_g(530) && m_comp.active())
        fail("cannot use G53 with cutter radius compensation on (G41/G42)");
    const bool exact = !m_options || m_options->exact_machine_moves;
    if (!exact && (block.has_g(530) || block.has_g(280) || block.has_g(300))) {
        machine_retract(block, !block.has_g(530));
        return;
    }
    if (block.has_g(280) || block.has_g(300))
        return home(block, block.has_g(300));
    if (block.has_g(530))
        return machine_move(block);
    const bool cycle = motion == 730 || motion == 740 || (motion >= 810 && motion <= 890);
    if ((block.has_axis() || explicit_motion) && !cycle)
        m_cycle_il_flag = false; // a motion that is not a cycle ends the cycles' initial level
    if (cycle && (block.has_axis() || explicit_motion)) {
        refuse_with_comp("use canned cycles");
        return canned_cycle(block, motion, previous);
    }
    if (!block.has_axis()) {
        const bool offsets = block.has('I') || block.has('J') || block.has('K');
        // Centre offsets and no end point: a full circle (LinuxCNC's reading).
        if ((motion == 20 || motion == 30) && offsets && !block.has('R'))
            return arc(block, motion == 20);
        if (motion == 20 || motion == 30 || motion == 50) {
            const bool explicit_code = block.has_g(motion);
            if (explicit_code || offsets || block.has('R'))
                fail("G" + std::to_string(motion / 10) + " without an end point (X Y Z)");
        }
        return;
    }
    switch (motion) {
    case -1:
        fail("axis words with no motion mode (after G80)");
    case 0:
        straight(block, true);
        break;
    case 10:
        straight(block, false);
        break;
    case 20:
        arc(block, true);
        break;
    case 30:
        arc(block, false);
        break;
    default:
        spline(block);
        break;
    }
}

void Machine::check_unused(const Block& block) const
{
    for (int i = 0; i < 26; ++i)
        if (block.values[i] && !block.used[i])
            fail("word " + block.words[i]->text + " has no command that uses it here");
}

} // namespace basso::gcode::detail
