#include "parser_words.hpp"

namespace basso::gcode::detail {

std::string line_label(int line_number)
{
    return "line " + std::to_string(line_number);
}

} // namespace basso::gcode::detail
