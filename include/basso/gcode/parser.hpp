#pragma once
/// The G-code parser: RS274/NGC text as LinuxCNC, GRBL, Mach3 and Fanuc-style
/// controllers read it, turned into canonical motions (motion.hpp). Its
/// parameters, expressions and O-word control flow are interp.hpp's; this
/// header says which words a block may hold and how they move.
///
/// Accepted: G0 G1 G2 G3 (IJK and R forms, planes G17/G18/G19, helical, P turns),
/// G4 P (seconds), G5 (cubic spline in XY: I J = first control point from the
/// start, P Q = second control point from the end; I J may be omitted after a
/// G5 to continue tangentially), G17-G19, G20/G21, G90/G91, G90.1/G91.1,
/// G40 G41 G42 G41.1 G42.1 (cutter radius compensation in G17 and G18, D from
/// the tool table or, with .1, the diameter; the compensated path is
/// LinuxCNC's, its errors too), G43 [H] / G43.1 / G43.2 H / G49 (tool length offsets from the tool
/// table, interp.hpp; G10 L1/L10/L11 write its lengths and radii), G54-G59.3
/// with G10 L2/L20, G92/G92.1/G92.2/G92.3
/// (LinuxCNC's offset, kept in program units), G53, G28/G30 and G28.1/G30.1
/// (InterpOptions::exact_machine_moves), polar @ ^, G61/G61.1/G64 [P Q],
/// canned cycles G73 G74 (G17) G81 G82 G83 G84 (G17) G85 G86 G87 (G17) G88 G89
/// with G98/G99, L and
/// G80, G93/G94/G95 (Motion::feed in mm/min), F S T, M0 M1 M2 M3 M4 M5 M6
/// M61 Q M7 M8 M9 M30 M48 M49 M50-M53 M60, A B C words that do not move, N
/// line numbers, ( ) and ; comments, '/' block delete (executed), several
/// words per block, '%' lines. Lines after M2/M30 are not read. Motions are
/// in machine coordinates: program + G5x + G92 + tool length offset.
///
/// parse_program does not know the machine: its G53, G28 and G30 are
/// simulated as a vertical rapid retract to the highest Z the program has
/// reached so far (at least Z 0).
/// Motion mode before the first G0/G1/... is G0 (as GRBL and Mach3 start).
#include "basso/gcode/motion.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace basso::gcode {

/// Largest coordinate, offset or radius accepted (mm): 10 km. Larger values
/// are errors, so absurd input cannot make the simulator hang.
constexpr double max_coordinate_mm = 1.0e7;
/// Largest feed rate accepted (mm/min).
constexpr double max_feed_mm_min = 1.0e7;
/// Largest dwell (s) and arc turn count (P) accepted.
constexpr double max_dwell_s = 1.0e6;
constexpr int max_arc_turns = 1000;

/// Where the tool in the spindle changes: an M6 or M61 line and the tool after it.
struct ToolSwitch {
    int line = 0;
    int tool = 0;
};

struct Program {
    std::vector<Motion> motions;
    bool uses_inches = false;              ///< the program switched to G20 at some point
    int tool_changes = 0;                  ///< M6 count
    std::vector<ToolSwitch> tool_switches; ///< every M6 and M61, in order
    std::vector<int> machine_moves;        ///< lines of G53/G28 moves (approximated)
};

/// Interprets a whole program: interpret(text, source) of interp.hpp with its
/// default options. The tool starts at X0 Y0 Z0, mm, absolute, G17,
/// spindle off, feed unset. `source` names the file in error messages.
/// Throws InputError(source, "line N", problem) for anything it does not
/// accept: an unknown or unsupported word ("unknown word G38.2"), a malformed
/// number, two words of one modal group, a feed move with no feed rate or
/// F0, an arc whose radius is zero or whose end is not on the circle, values
/// beyond the limits above, an unclosed comment.
Program parse_program(std::string_view text, const std::string& source);

} // namespace basso::gcode
