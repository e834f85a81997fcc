#pragma once
// Internal to the parser: splitting one line of G-code into words.
#include <string>
#include <string_view>
#include <vector>

namespace basso::gcode::detail {

struct Word {
    char letter = 0; // upper case
    double value = 0.0;
    std::string text; // as written, upper case, spaces removed ("G38.2")
};

struct Line {
    std::vector<Word> words;
    bool skip = false; // a '%' line
};

/// Splits one line (no newline) into words, dropping comments and N words.
/// Throws InputError(source, "line N", ...) for a stray character, a letter
/// without a number, a malformed or non-finite number, an unclosed comment.
Line split_words(std::string_view line, int line_number, const std::string& source);

/// "line N"
std::string line_label(int line_number);

} // namespace basso::gcode::detail
