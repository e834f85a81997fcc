#pragma once
/// Seeded random RS274/NGC programs that LinuxCNC accepts: parameters,
/// expressions with every operator and function, O-word subs, ifs and loops,
/// G0/G1/G2/G3 in G17/G18/G19, G20/G21, G90/G91, G92/G92.1/G92.2/G92.3,
/// G54-G59.3 with G10 L2/L20, G43.1/G49, G53, G28/G30 and G28.1/G30.1,
/// polar @ ^, turned systems (G10 L2 R) if asked (header-only test support). parameter_file() gives
/// the controller's offsets the program starts with (a .var file, inches).
///
/// Every arc is valid wherever the tool is: full circles from centre offsets,
/// and half circles whose end is written from the current point (#<_x> ...
/// in G90, or an offset in G91). Modal changes happen outside ifs and loops,
/// so the generator always knows the plane, units and distance mode; the
/// subroutines make only straight moves, so they run in any state.
#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace basso::test {

class NgcGenerator {
public:
    /// `rotations`: the coordinate systems are turned (G10 L2 R, and R in
    /// the parameter file), and the program stays in G17: basso refuses
    /// G18/G19 arcs in a turned system.
    explicit NgcGenerator(std::uint32_t seed, bool rotations = false)
        : m_rng(seed), m_rotations(rotations)
    {
    }

    std::string program(int statements)
    {
        std::string out;
        const bool percent = chance(0.3);
        if (percent)
            out += "%\n";
        if (chance(0.3))
            out += "O1000 (PROGRAM NUMBER)\n";
        out += "G21 G90 G17 F500\n#<a> = 1.5\n#<b> = -2\n#<_g1> = 3\n";
        // The standalone rs274 starts at program point -G5x, unturned (its
        // canon ignores the rotation there), basso at machine 0: a first move
        // that names X Y Z puts both at the same point.
        if (m_rotations)
            out += "G0 X0 Y0 Z0\n";
        define_subs(out);
        for (int i = 0; i < statements; ++i)
            statement(out, 0);
        out += "M2\n";
        if (percent)
            out += "%\n";
        return out;
    }

    /// Offsets for the G28/G30 positions and the nine coordinate systems, in
    /// inches (the standalone rs274's machine units), as a .var file.
    std::string parameter_file()
    {
        std::string out;
        for (const int base : {5161, 5181})
            for (int i = 0; i < 3; ++i)
                out += std::to_string(base + i) + "\t" + number(-1, 1) + "\n";
        out += "5220\t" + std::to_string(uniform(1, 9)) + ".000000\n";
        for (int system = 1; system <= 9; ++system) {
            for (int i = 0; i < 3; ++i)
                out += std::to_string(5201 + 20 * system + i) + "\t" + number(-1, 1) + "\n";
            if (m_rotations && chance(0.6))
                out += std::to_string(5210 + 20 * system) + "\t" + number(-180, 180) + "\n";
        }
        return out;
    }

private:
    int uniform(int a, int b) { return std::uniform_int_distribution<int>(a, b)(m_rng); }
    bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(m_rng) < p; }
    std::string number(double a, double b)
    {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.4f",
                      std::uniform_real_distribution<double>(a, b)(m_rng));
        return buffer;
    }
    std::string label() { return std::to_string(++m_label); }

    // An atom an expression may read here.
    std::string atom()
    {
        // Positions are read rounded to 1 um: with offsets they differ from
        // rs274's in the last bits (it converts units by 1/0.03937007874016
        // in places, by 25.4 in others), which MOD and ACOS would magnify.
        std::vector<std::string> atoms = {number(-9, 9),
                                          "#" + std::to_string(uniform(1, 9)),
                                          "#<_g1>",
                                          "[ROUND[#<_x> * 1000] / 1000]",
                                          "[ROUND[#5421 * 1000] / 1000]",
                                          "[ROUND[#<_y> * 1000] / 1000]"};
        if (m_in_sub)
            atoms.push_back("#<s>");
        else
            atoms.insert(atoms.end(), {"#<a>", "#<b>"});
        return atoms[static_cast<std::size_t>(uniform(0, static_cast<int>(atoms.size()) - 1))];
    }

    // A bracketed expression whose value stays moderate.
    std::string expr(int depth)
    {
        if (depth <= 0 || chance(0.25))
            return "[" + atom() + "]";
        const std::string a = expr(depth - 1), b = expr(depth - 1);
        switch (uniform(0, 14)) {
        case 0:
            return "[" + a + " + " + b + "]";
        case 1:
            return "[" + a + " - " + b + "]";
        case 2:
            return "[" + a + " * " + b + " MOD 50]";
        case 3:
            return "[" + a + " / [ABS" + b + " + 1]]";
        case 4:
            return "[" + a + " MOD " + std::to_string(uniform(2, 9)) + "]";
        case 5:
            return "[[ABS" + a + " MOD 4] ** " + std::to_string(uniform(0, 3)) + "]";
        case 6: {
            static const char* const cmp[] = {"EQ", "NE", "GT", "GE", "LT", "LE"};
            return "[" + a + " " + cmp[uniform(0, 5)] + " " + b + "]";
        }
        case 7: {
            static const char* const logic[] = {"AND", "OR", "XOR"};
            return "[" + a + " " + logic[uniform(0, 2)] + " " + b + "]";
        }
        case 8: {
            static const char* const f[] = {"SIN", "COS", "ABS", "FIX", "FUP", "ROUND"};
            return "[" + std::string(f[uniform(0, 5)]) + a + "]";
        }
        case 9:
            return "[ATAN" + a + "/" + b + "]";
        case 10:
            return "[SQRT[ABS" + a + "]]";
        case 11:
            return "[LN[ABS" + a + " + 1]]";
        case 12:
            return "[EXP[ABS" + a + " MOD 3]]";
        case 13:
            return "[ASIN[" + a + " MOD 1] + ACOS[" + b + " MOD 1]]";
        default:
            return "[-" + a + " + " + b + " * 2 - 1]";
        }
    }

    std::string coordinate()
    {
        const double range = m_inch ? 1.0 : 25.0;
        if (chance(0.5))
            return number(-range, range);
        return "[" + expr(2) + " MOD " + std::to_string(2 * range) + " - " + std::to_string(range) +
               "]";
    }

    std::string straight()
    {
        std::string s = chance(0.5) ? "G0" : "G1";
        if (!m_incremental && m_plane == 0 && chance(0.15)) // polar: both words, valid anywhere
            return s + " @" + coordinate() + " ^" + number(-180, 180) + "\n";
        static const char axes[] = {'X', 'Y', 'Z'};
        const int first = uniform(0, 2), count = uniform(1, 3);
        for (int i = 0; i < count; ++i)
            s += std::string(" ") + axes[(first + i) % 3] + coordinate();
        return s + "\n";
    }

    // Half circles and full circles that are valid from any point.
    std::string arc()
    {
        const char* const code = chance(0.5) ? "G2" : "G3";
        // (u, v) of the plane and their centre words: G17 X Y / I J, G18 Z X / K I, G19 Y Z / J K.
        static const char axes[3][2] = {{'X', 'Y'}, {'Z', 'X'}, {'Y', 'Z'}};
        static const char words[3][2] = {{'I', 'J'}, {'K', 'I'}, {'J', 'K'}};
        static const char* const here[3] = {"#<_x>", "#<_z>", "#<_y>"};
        const char* u = &axes[m_plane][0];
        const char* w = &words[m_plane][0];
        const std::string r = number(m_inch ? 0.05 : 1.0, m_inch ? 0.5 : 10.0);
        std::string s = code;
        switch (uniform(0, 2)) {
        case 0: // full circle, maybe a helix along the plane's normal
            s += std::string(" ") + w[0] + r + " " + w[1] + number(-1, 1);
            if (chance(0.4)) {
                const char normal = m_plane == 0 ? 'Z' : m_plane == 1 ? 'Y' : 'X';
                s += std::string(" ") + normal + coordinate();
                if (chance(0.5))
                    s += " P" + std::to_string(uniform(1, 3));
            }
            break;
        case 1: // half circle, centre words
            s += std::string(" ") + u[0] +
                 (m_incremental ? "[2*" + r + "]"
                                : "[" + std::string(here[m_plane]) + " + 2*" + r + "]") +
                 " " + w[0] + r;
            break;
        default: // R form, end at 2r/3 .. along u
            s += std::string(" ") + u[0] +
                 (m_incremental ? "[" + r + "]"
                                : "[" + std::string(here[m_plane]) + " + " + r + "]") +
                 " R" + (chance(0.5) ? "" : "-") + r;
            break;
        }
        return s + "\n";
    }

    void offsets(std::string& out)
    {
        static const char* const systems[] = {"G54", "G55",   "G56",   "G57",  "G58",
                                              "G59", "G59.1", "G59.2", "G59.3"};
        const double range = m_inch ? 1.0 : 25.0;
        switch (uniform(0, 6)) {
        case 0:
            out += std::string(systems[uniform(0, 8)]) + "\n";
            break;
        case 1:
            out += "G10 L2 P" + std::to_string(uniform(0, 9)) + " X" + number(-range, range) +
                   (chance(0.5) ? " Y" + number(-range, range) : "") +
                   (chance(0.5) ? " Z" + number(-range / 5, range / 5) : "") +
                   (m_rotations && chance(0.6) ? " R" + number(-360, 360) : "") + "\n";
            break;
        case 2:
            out += "G10 L20 P" + std::to_string(uniform(0, 9)) + " X" + coordinate() +
                   (chance(0.5) ? " Z" + number(-range / 5, range / 5) : "") + "\n";
            break;
        case 3:
            m_tool_offset = chance(0.6);
            out += m_tool_offset ? "G43.1 Z" + number(-range / 5, range / 5) + "\n" : "G49\n";
            break;
        case 4:
            // rs274 2.9.0's G53/G28/G30 take a G43.1 offset set in other units
            // unconverted: the generator keeps them apart.
            if (m_tool_offset)
                out += "G49\n";
            m_tool_offset = false;
            if (m_incremental)
                out += chance(0.5) ? "G28 Z0\n" : "G30 X0 Y0\n"; // the waypoint: no move
            else
                out += std::string(chance(0.5) ? "G28" : "G30") +
                       (chance(0.5) ? "" : " Z" + number(-range / 5, range / 5)) + "\n";
            break;
        case 5:
            out += chance(0.5) ? "G28.1\n" : "G30.1\n";
            break;
        default:
            if (m_tool_offset)
                out += "G49\n";
            m_tool_offset = false;
            if (!m_incremental)
                out += std::string(chance(0.5) ? "G53 G0" : "G53 G1") + " Z" +
                       number(-range / 5, range / 5) + (chance(0.5) ? " X" + coordinate() : "") +
                       "\n";
            break;
        }
    }

    // A canned cycle (R above the bottom in either distance mode), maybe
    // repeated, maybe continued by a block of axis words, then G80.
    void cycle(std::string& out)
    {
        static const char* const codes[] = {"G81", "G82", "G83", "G73", "G85", "G86", "G89"};
        const int k = uniform(0, 6);
        const double range = m_inch ? 1.0 : 25.0, step = m_inch ? 0.04 : 1.0;
        static const char axes[3][3] = {{'X', 'Y', 'Z'}, {'Z', 'X', 'Y'}, {'Y', 'Z', 'X'}};
        const char* ax = axes[m_plane];
        std::string words =
            std::string(" ") + ax[0] + number(-range, range) + " " + ax[1] + number(-range, range);
        if (m_incremental)
            words += std::string(" ") + ax[2] + number(-3 * step, -0.5 * step) + " R" +
                     number(-2 * step, 2 * step);
        else {
            const std::string bottom = number(-3 * step, 0);
            words += std::string(" ") + ax[2] + bottom + " R[" + bottom + " + " +
                     number(0.1 * step, 3 * step) + "]";
        }
        if (k == 1 || k == 5 || k == 6)
            words += " P" + number(0, 1);
        if (k == 2 || k == 3)
            words += " Q" + number(0.3 * step, 2 * step);
        if (chance(0.3))
            words += " L" + std::to_string(uniform(1, 3));
        out += std::string(chance(0.5) ? "G98 " : "G99 ") + (k == 5 ? "M3 S1000 " : "") + codes[k] +
               words + "\n";
        if (chance(0.5))
            out += std::string(1, ax[0]) + number(-range, range) + "\n";
        out += "G80\n";
    }

    void modal(std::string& out)
    {
        if (chance(0.2))
            return cycle(out);
        if (chance(0.4))
            return offsets(out);
        switch (uniform(0, 3)) {
        case 3: {
            static const char* const g92[] = {"G92.1\n", "G92.2\n", "G92.3\n"};
            if (chance(0.5))
                out += "G92 X" + coordinate() + " Z" + number(-2, 2) + "\n";
            else
                out += g92[uniform(0, 2)];
            break;
        }
        case 0:
            m_plane = m_rotations ? 0 : uniform(0, 2);
            out += m_plane == 0 ? "G17\n" : m_plane == 1 ? "G18\n" : "G19\n";
            break;
        case 1:
            // rs274 2.9.0 keeps a G43.1 offset's number across G20/G21 and
            // moves by the difference unconverted when it next changes.
            if (m_tool_offset)
                out += "G49\n";
            m_tool_offset = false;
            m_inch = !m_inch;
            out += m_inch ? "G20\n" : "G21\n";
            break;
        default:
            m_incremental = !m_incremental;
            out += m_incremental ? "G91\n" : "G90\n";
            break;
        }
    }

    void define_subs(std::string& out)
    {
        m_in_sub = true;
        for (int k = 0; k < 3; ++k) {
            const std::string name = "<s" + std::to_string(k) + ">";
            out += "o" + name + " sub\n#<s> = [#1 + #2]\n";
            for (int i = uniform(1, 4); i > 0; --i) {
                if (k > 0 && chance(0.3))
                    out +=
                        "o<s" + std::to_string(k - 1) + "> call " + expr(1) + " " + expr(1) + "\n";
                else if (chance(0.3))
                    out += "#" + std::to_string(uniform(1, 9)) + " = " + expr(2) + "\n";
                else
                    out += "G1 X[#<s> MOD 10] Y[" + expr(1) + " MOD 20 - 10]\n";
                if (chance(0.2)) {
                    const std::string l = label();
                    out += "o" + l + " if [#1 GT #2]\no" + name + " return [#<s> * 2]\no" + l +
                           " endif\n";
                }
            }
            out += "o" + name + " endsub" + (chance(0.5) ? " [#<s>]" : "") + "\n";
        }
        m_in_sub = false;
    }

    // LinuxCNC refuses lines over 255 characters: draw again until none is.
    void statement(std::string& out, int depth)
    {
        for (;;) {
            std::string s;
            one_statement(s, depth);
            std::size_t longest = 0;
            for (std::size_t start = 0, end; start < s.size(); start = end + 1) {
                end = s.find('\n', start);
                longest = std::max(longest, end - start);
            }
            if (longest < 250) {
                out += s;
                return;
            }
        }
    }

    void one_statement(std::string& out, int depth)
    {
        const int kind = uniform(0, depth < 2 ? 13 : 6);
        if (chance(0.1))
            out += "N" + std::to_string(uniform(1, 9999)) + " ";
        switch (kind) {
        case 0:
        case 1:
            out += straight();
            break;
        case 2:
            out += arc();
            break;
        case 3: {
            const int n = uniform(1, 9);
            // Two settings on one line: the second reads the old value.
            out += "#" + std::to_string(n) + " = " + expr(3) + " #" +
                   std::to_string(uniform(1, 9)) + " = [#" + std::to_string(n) + " + 1]\n";
            break;
        }
        case 4:
            out += std::string(chance(0.5)   ? "#<a>"
                               : chance(0.5) ? "#<b>"
                                             : "#<_g1>") +
                   " = " + expr(3) + (chance(0.3) ? " (set it)" : "") + "\n";
            break;
        case 5:
            out += "F[" + expr(1) + " MOD 500 + 100]\n";
            break;
        case 6:
            if (depth == 0)
                modal(out);
            else
                out += "G4 P0.25\n";
            break;
        case 7:
        case 8:
            branch(out, depth);
            break;
        case 9:
            while_loop(out, depth);
            break;
        case 10:
            repeat_loop(out, depth);
            break;
        case 11:
            do_loop(out, depth);
            break;
        default:
            out +=
                "o<s" + std::to_string(uniform(0, 2)) + "> call " + expr(2) + " " + expr(1) + "\n";
            if (chance(0.5))
                out += "#<a> = [#<_value> MOD 20]\n";
            break;
        }
    }

    void body(std::string& out, int depth)
    {
        for (int i = uniform(1, 3); i > 0; --i)
            statement(out, depth + 1);
    }

    void branch(std::string& out, int depth)
    {
        const std::string l = label();
        out += "o" + l + " if " + expr(2) + "\n";
        body(out, depth);
        if (chance(0.5)) {
            out += "o" + l + " elseif " + expr(2) + "\n";
            body(out, depth);
        }
        if (chance(0.5)) {
            out += "o" + l + " else\n";
            body(out, depth);
        }
        out += "o" + l + " endif\n";
    }

    void while_loop(std::string& out, int depth)
    {
        const std::string l = label(), counter = "#<w" + l + ">";
        out += counter + " = 0\no" + l + " while [" + counter + " LT " +
               std::to_string(uniform(0, 3)) + "]\n" + counter + " = [" + counter + " + 1]\n";
        if (chance(0.4)) {
            const std::string l2 = label();
            // No break: rs274 2.9.0 leaves its doing_break flag set after a
            // break in a while loop, which ends the next do loop early.
            out +=
                "o" + l2 + " if [" + counter + " EQ 2]\no" + l + " continue\no" + l2 + " endif\n";
        }
        body(out, depth);
        out += "o" + l + " endwhile\n";
    }

    void repeat_loop(std::string& out, int depth)
    {
        const std::string l = label();
        out += "o" + l + " repeat [" + std::to_string(uniform(0, 3)) + "]\n";
        body(out, depth);
        out += "o" + l + " endrepeat\n";
    }

    void do_loop(std::string& out, int depth)
    {
        const std::string l = label(), counter = "#<d" + l + ">";
        out += counter + " = 0\no" + l + " do\n" + counter + " = [" + counter + " + 1]\n";
        body(out, depth);
        out += "o" + l + " while [" + counter + " LT " + std::to_string(uniform(1, 3)) + "]\n";
    }

    std::mt19937 m_rng;
    int m_label = 100;
    bool m_rotations = false;
    int m_plane = 0; // 0 G17, 1 G18, 2 G19
    bool m_inch = false;
    bool m_incremental = false;
    bool m_in_sub = false;
    bool m_tool_offset = false; // a G43.1 offset is in effect
};

} // namespace basso::test
