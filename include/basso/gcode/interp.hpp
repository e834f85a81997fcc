#pragma once
/// The RS274/NGC interpreter: a program's text, with LinuxCNC's parameters,
/// expressions and O-word control flow, executed into canonical motions
/// (motion.hpp) in machine millimetres. LinuxCNC's interpreter (`rs274`) is
/// the reference; the tests compare the two move by move.
///
/// Read as LinuxCNC reads it:
/// - numbered parameters #1 .. #5601 (unset ones read 0; #5220 reads 1, the
///   G54 system; #5210-#5213 the G92 offset; #5400 the tool in the spindle;
///   #5420-#5428 the position in program coordinates and units), local #<name> and global #<_name>
///   named parameters (an unset one is an error naming it), and the read-only globals #<_x> #<_y>
///   #<_z> #<_metric> #<_imperial> #<_absolute> #<_incremental> #<_feed>
///   #<_rpm> #<_current_tool> #<_selected_tool> #<_plane> #<_motion_mode>
///   #<_coord_system> #<_value> #<_value_returned>;
/// - expressions [ ] with ** * / MOD + - EQ NE GT GE LT LE AND OR XOR
///   (LinuxCNC's precedence, left to right), unary - and +, and ABS ACOS ASIN
///   ATAN[y]/[x] COS EXP FIX FUP ROUND LN SIN SQRT TAN EXISTS[#<name>]
///   (angles in degrees); `#n = value` settings take effect after the whole
///   line is read;
/// - O-words: sub/endsub/return [value], call [arg] ... (#1-#30, saved and
///   restored around the call, with a scope of local named parameters),
///   if/elseif/else/endif, while/endwhile, do/while, repeat/endrepeat,
///   break/continue; a sub not in the program is read from NAME.ngc in the
///   program's folder or a folder of `subroutine_path`; Fanuc-style
///   M98 P<n> [L<count>] to a bare O<n> line and M99 back (M99 outside a
///   subprogram ends the program); a bare O line otherwise (O1000,
///   O0000(NAME)) is a program number and does nothing;
/// - '%' as the first line opens the program and a later '%' line ends it.
///
/// The words a block may hold and how they move are parser.hpp's.
#include "basso/gcode/parser.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace basso::gcode {

/// One tool of a controller's tool table (LinuxCNC's .tbl), sizes in mm.
struct ToolTableEntry {
    int number = 0;           ///< T
    int pocket = 0;           ///< P
    double length_mm = 0.0;   ///< Z: the tool length offset G43 applies
    double diameter_mm = 0.0; ///< D; negative puts G41/G42 on the other side
    std::string comment;      ///< the text after ';', blanks trimmed
    int line = 0;             ///< line of the table
};

struct InterpOptions {
    /// Folders searched, after the program's own, for NAME.ngc when
    /// `o<name> call` names a subroutine the program does not define.
    std::vector<std::string> subroutine_path;
    /// Blocks (lines read, including skipped and repeated ones) after which
    /// the program is stopped as an endless loop.
    std::uint64_t max_blocks = 10'000'000;
    /// Parameters the controller already holds (number, value in machine
    /// units), as a LinuxCNC .var file keeps them (read_parameter_file):
    /// #5161-#5169 the G28 position, #5181-#5189 G30's, #5211-#5219 the G92
    /// offset, #5220 the coordinate system in use at the start (1 = G54 ..
    /// 9 = G59.3), #5221-#5390 the G54-G59.3 offsets (20 a system).
    std::vector<std::pair<int, double>> parameters;
    /// The tool table: G43 H<n> applies tool n's length (G43 alone: the tool
    /// in the spindle's; a tool not in a table is an error, and without a
    /// table every length is 0); every motion carries its tool's length
    /// (Motion::tool_length).
    std::vector<ToolTableEntry> tools;
    /// mm: the diameter G41/G42 compensate by when there is no tool table
    /// (simulate's --tool, the one cutter of the program); 0: none, and
    /// G41/G42 without a table are an error.
    double comp_diameter_mm = 0.0;
    /// mm per machine unit, the unit of `parameters`: 1 for a mm machine,
    /// 25.4 for an inch machine (LinuxCNC's standalone rs274 is one).
    double machine_unit_mm = 1.0;
    /// G53, G28 and G30 move to their machine positions (the offsets are the
    /// controller's, given above or zero). False: the machine's coordinates
    /// are unknown and each such move is simulated as a vertical rapid to the
    /// highest Z so far (at least Z 0), listed in Program::machine_moves.
    bool exact_machine_moves = true;
};

/// A LinuxCNC parameter file (.var): one "NUMBER VALUE" a line, numbers
/// 1 .. 5601, blank lines ignored. Throws InputError(source, "line N", ...)
/// for anything else.
std::vector<std::pair<int, double>> read_parameter_file(std::string_view text,
                                                        const std::string& source);

/// A LinuxCNC tool table (.tbl): one tool a line, "T1 P1 Z12.5 D3.175
/// ;comment" (words in any order, X Y A B C U V W I J Q and R read and
/// ignored), lengths and diameters in `unit_mm` mm (the machine's units:
/// 25.4 for an inch machine). Throws InputError(source, "line N", ...) for
/// a line without T, an unknown word, a malformed number, a tool twice.
std::vector<ToolTableEntry> read_tool_table(std::string_view text, const std::string& source,
                                            double unit_mm = 1.0);

/// Interprets a whole program. `source` is the file's path: it names the file
/// in messages and its folder is searched for subroutine files. Throws
/// InputError(file, "line N", problem) for anything it does not accept,
/// including the limit on blocks, an unset named parameter, an O-word
/// without its end ("O-word 'o100 sub' without 'endsub'"), a subroutine that
/// no file defines.
Program interpret(std::string_view text, const std::string& source,
                  const InterpOptions& options = {});

/// One line per canonical call, in the style of LinuxCNC's `rs274 -g` but
/// always in mm and absolute machine coordinates:
///   "  12 STRAIGHT_FEED(1.0000, 2.0000, -1.0000)" (12: the program's line),
/// STRAIGHT_TRAVERSE(x, y, z), STRAIGHT_FEED(x, y, z),
/// ARC_FEED(first_end, second_end, first_centre, second_centre, rotation,
/// axis_end) with rs274's axis order per plane (XY: x y z, XZ: z x y,
/// YZ: y z x) and rotation +turns counter-clockwise, -turns clockwise,
/// SPLINE_FEED(x, y, z, c1x, c1y, c2x, c2y), DWELL(seconds).
std::string canonical_text(const Program& program);

} // namespace basso::gcode
