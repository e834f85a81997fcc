#include "basso/gcode/parser.hpp"

#include "basso/gcode/interp.hpp"

namespace basso::gcode {

Program parse_program(std::string_view text, const std::string& source)
{
    InterpOptions options;
    options.exact_machine_moves = false; // a program file does not say where the machine is
    return interpret(text, source, options);
}

} // namespace basso::gcode
