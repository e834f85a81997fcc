#pragma once
// Internal to the parser: one word of a block, after its value was read.
#include <string>

namespace basso::gcode::detail {

struct Word {
    char letter = 0; // upper case
    double value = 0.0;
    std::string text; // as written, upper case, blanks removed ("G38.2", "X[#1+2]")
};

/// "line N"
std::string line_label(int line_number);

} // namespace basso::gcode::detail
