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
#include <vector>

namespace basso::gcode {

struct InterpOptions {
    /// Folders searched, after the program's own, for NAME.ngc when
    /// `o<name> call` names a subroutine the program does not define.
    std::vector<std::string> subroutine_path;
    /// Blocks (lines read, including skipped and repeated ones) after which
    /// the program is stopped as an endless loop.
    std::uint64_t max_blocks = 10'000'000;
};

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
