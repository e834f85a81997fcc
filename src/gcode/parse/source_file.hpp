#pragma once
// Internal to the interpreter: a program or subroutine file, and where its
// O-word lines are (found once, so that control flow jumps instead of
// re-reading the lines it skips).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace basso::gcode::detail {

enum class OKind {
    bare, ///< "O1000" alone: a program number, or a subprogram for M98
    sub,
    endsub,
    call,
    return_,
    do_,
    while_,
    repeat,
    endrepeat,
    endwhile,
    if_,
    elseif,
    else_,
    endif,
    break_,
    continue_,
    unknown, ///< an O-word with a command this interpreter does not know
    dynamic  ///< a label that is an expression (o[#1]): not supported
};

/// One O-word line.
struct OLine {
    std::size_t pos = 0;  ///< offset of the line's first character
    std::size_t next = 0; ///< offset of the next line (text size + 1 at the end)
    int line = 0;         ///< 1-based line number
    OKind kind = OKind::unknown;
    std::string label;    ///< "100" for o0100, "name" for o<name>
    std::size_t rest = 0; ///< offset of what follows the command in the cleaned line
};

/// The label and command of a cleaned line that starts with an O word
/// (after '/' and an N number); false if it does not.
bool read_oword(std::string_view clean, OLine& out);
/// Where a cleaned line's words start: after '/' and an N number.
std::size_t block_start(std::string_view clean);

struct SourceFile {
    std::string name;      ///< for messages
    std::string owned;     ///< the text of a file read from disk
    std::string_view text; ///< the whole text
    std::vector<OLine> olines;

    /// Finds every O-word line (lines whose first word is O).
    void scan();
    /// First O line at or after offset `from` with `label` and one of `kinds`; null if none.
    const OLine* find(std::size_t from, std::string_view label,
                      std::initializer_list<OKind> kinds) const;
};

} // namespace basso::gcode::detail
