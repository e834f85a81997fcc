#pragma once
// Internal to the interpreter: one line of RS274/NGC text made readable the
// way LinuxCNC reads it (lower case, blanks and comments gone), and a cursor
// over it that reads numbers, parameters and bracketed expressions.
#include <string>
#include <string_view>

namespace basso::gcode::detail {

/// What an expression may read. Implemented by the interpreter.
class ParameterSource {
public:
    /// #index, 1 <= index < max_parameter; throws InputError when out of range.
    virtual double numbered(int index) = 0;
    /// #<name> (lower case, no blanks); throws InputError when it was never set.
    virtual double named(std::string_view name) = 0;
    virtual bool exists(std::string_view name) = 0;

protected:
    ~ParameterSource() = default;
};

/// Numbered parameters are #1 .. #5601 (LinuxCNC's RS274NGC_MAX_PARAMETERS).
constexpr int max_parameter = 5602;

struct CleanLine {
    std::string text;     ///< lower case, no blanks, no comments
    bool percent = false; ///< the line is a '%' line
};

/// Cleans one line (no newline): lower case outside comments, spaces and tabs
/// removed, ( ) and ; comments dropped. Throws InputError(source, "line N", ...)
/// for an unclosed or nested comment and for a NUL byte.
void clean_line(std::string_view raw, CleanLine& out, const std::string& source, int line);

/// A cursor over a cleaned line.
class LineReader {
public:
    LineReader(std::string_view text, ParameterSource& parameters, const std::string& source,
               int line)
        : m_text(text), m_parameters(parameters), m_source(source), m_line(line)
    {
    }

    bool at_end() const noexcept { return m_pos >= m_text.size(); }
    char peek() const noexcept { return at_end() ? '\0' : m_text[m_pos]; }
    std::size_t pos() const noexcept { return m_pos; }
    void set_pos(std::size_t pos) noexcept { m_pos = pos; }
    std::string_view text() const noexcept { return m_text; }
    /// Consumes `word` if the text continues with it.
    bool accept(std::string_view word);

    /// A real value: a number, [expression], #parameter, unary function, or
    /// one of these after '-' or '+'. `what` names the word in messages.
    double real_value(char what);
    /// A bracketed expression; the cursor is at '['.
    double expression();
    /// A real value that must be within 0.0001 of a whole number.
    int integer_value(char what);
    /// <name>: the cursor is at '<'; returns the name without brackets.
    std::string_view name();
    /// Parameter number or name after '#' (cursor after '#'); for settings.
    int parameter_index();

    [[noreturn]] void fail(const std::string& problem) const;

private:
    double number(char what);
    double parameter();
    double function(char what);
    double binary(int level);
    int binary_operator(int level);

    std::string_view m_text;
    std::size_t m_pos = 0;
    ParameterSource& m_parameters;
    const std::string& m_source;
    int m_line;
    int m_depth = 0;
};

} // namespace basso::gcode::detail
