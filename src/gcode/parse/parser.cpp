#include "basso/gcode/parser.hpp"

#include "parser_block.hpp"
#include "parser_words.hpp"

#include "basso/core/error.hpp"

#include <algorithm>

namespace basso::gcode {

Program parse_program(std::string_view text, const std::string& source)
{
    detail::Interpreter interpreter(source);
    interpreter.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
    int line_number = 0;
    std::size_t pos = 0;
    while (pos <= text.size() && !interpreter.finished()) {
        const std::size_t newline = text.find('\n', pos);
        const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
        ++line_number;
        const std::string_view line = text.substr(pos, end - pos);
        if (line.find('\0') != std::string_view::npos)
            throw InputError(source, detail::line_label(line_number), "NUL byte in the program");
        const detail::Line words = detail::split_words(line, line_number, source);
        if (!words.skip && !words.words.empty())
            interpreter.execute(words.words, line_number);
        if (newline == std::string_view::npos)
            break;
        pos = newline + 1;
    }
    return interpreter.take_program();
}

} // namespace basso::gcode
