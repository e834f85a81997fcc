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
    case 800:
        return 1; // motion
    case 40:
    case 280:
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
        return 7;
    case 430:
    case 490:
        return 8;
    case 540:
    case 550:
    case 560:
    case 570:
    case 580:
    case 590:
        return 12;
    case 610:
    case 611:
    case 640:
        return 13;
    case 940:
        return 5;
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
        return 6;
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
        static const std::string value_letters = "FHIJKPQRSTXYZ";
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
    if (block.has_m(2) || block.has_m(30))
        m_finished = true;
}

// Everything that changes state but does not move, in RS274/NGC order
// (units first, so that F is read in the units of its own block).
void Machine::apply_settings(Block& block)
{
    if (block.has_g(200) || block.has_g(210)) {
        const bool inches = block.has_g(200);
        if (inches != m_inches) { // LinuxCNC converts its position and offsets
            const double f = inches ? 1.0 / 25.4 : 25.4;
            for (Vec3* v : {&m_units_pos, &m_g92, &m_g92_saved})
                *v = {v->x * f, v->y * f, v->z * f};
        }
        m_inches = inches;
        m_program.uses_inches = m_program.uses_inches || m_inches;
    }
    if (block.has('F')) {
        const double feed = block.take('F') * (m_inches ? 25.4 : 1.0);
        if (!(feed > 0.0))
            fail("feed rate must be > 0 (" + block.text('F') + ")");
        if (feed > max_feed_mm_min)
            fail("feed rate out of range (" + block.text('F') + ")");
        m_feed = feed;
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
        case 911:
            m_arc_incremental = true;
            break;
        case 430:
            if (block.has('H'))
                block.take('H');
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

void Machine::apply_m_codes(const Block& block)
{
    for (const int code : block.m_codes) {
        if (code == 6) {
            m_tool = m_next_tool;
            ++m_program.tool_changes;
        } else if (code == 3 || code == 4 || code == 5) {
            m_spindle = code;
        }
    }
}

void Machine::run_motion(Block& block)
{
    if (block.has_g(40))
        dwell(block); // before the motion of its block, as LinuxCNC orders them
    int motion = m_motion;
    for (const int code : block.g_codes)
        if (g_group(code) == 1)
            motion = m_motion = code == 800 ? -1 : code;
    for (const int code : {920, 921, 922, 923})
        if (block.has_g(code))
            return set_g92(block, code);
    if (block.has_g(530) || block.has_g(280)) {
        machine_retract(block, block.has_g(280));
        return;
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
