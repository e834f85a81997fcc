#include "basso/gcode/parser.hpp"

#include "basso/gcode/interp.hpp"

namespace basso::gcode {

Program parse_program(std::string_view text, const std::string& source)
{
    return interpret(text, source);
}

} // namespace basso::gcode
