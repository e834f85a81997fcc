// The files a LinuxCNC controller keeps: its parameter file (.var) and its
// tool table (.tbl) (interp.hpp).
#include "basso/gcode/interp.hpp"

#include "basso/core/error.hpp"
#include "line_reader.hpp"
#include "parser_words.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace basso::gcode {

namespace {

bool blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r';
}

/// The number at the start of `text` (all of it), or false.
bool read_number(std::string_view text, double& value)
{
    if (text.empty() || text.size() > 64)
        return false;
    const std::string s(text);
    char* end = nullptr;
    errno = 0;
    value = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && errno == 0 && std::isfinite(value);
}

/// Splits a line at blanks.
std::vector<std::string_view> fields(std::string_view line)
{
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && blank(line[i]))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && !blank(line[i]))
            ++i;
        if (i > start)
            out.push_back(line.substr(start, i - start));
    }
    return out;
}

template <typename F> void for_each_line(std::string_view text, F&& f)
{
    int number = 0;
    for (std::size_t start = 0; start <= text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos)
            end = text.size();
        f(text.substr(start, end - start), ++number);
        start = end + 1;
    }
}

std::string trimmed(std::string_view s)
{
    while (!s.empty() && blank(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && blank(s.back()))
        s.remove_suffix(1);
    return std::string(s);
}

} // namespace

std::vector<std::pair<int, double>> read_parameter_file(std::string_view text,
                                                        const std::string& source)
{
    std::vector<std::pair<int, double>> out;
    for_each_line(text, [&](std::string_view line, int number) {
        const std::vector<std::string_view> f = fields(line);
        if (f.empty())
            return;
        double index = 0.0, value = 0.0;
        if (f.size() != 2 || !read_number(f[0], index) || !read_number(f[1], value))
            throw InputError(source, detail::line_label(number),
                             "expected a parameter number and its value (\"5221 10.0\")");
        if (index != std::floor(index) || index < 1 || index >= detail::max_parameter)
            throw InputError(source, detail::line_label(number),
                             "parameter number out of range (1-5601): " + std::string(f[0]));
        out.emplace_back(static_cast<int>(index), value);
    });
    return out;
}

std::vector<ToolTableEntry> read_tool_table(std::string_view text, const std::string& source,
                                            double unit_mm)
{
    std::vector<ToolTableEntry> out;
    for_each_line(text, [&](std::string_view line, int number) {
        const std::size_t semicolon = line.find(';');
        const std::vector<std::string_view> words =
            fields(line.substr(0, std::min(semicolon, line.size())));
        if (words.empty())
            return;
        const auto fail = [&](const std::string& problem) {
            throw InputError(source, detail::line_label(number), problem);
        };
        ToolTableEntry t;
        t.line = number;
        if (semicolon != std::string_view::npos)
            t.comment = trimmed(line.substr(semicolon + 1));
        bool has_t = false;
        for (const std::string_view w : words) {
            const char letter = static_cast<char>(w[0] >= 'a' && w[0] <= 'z' ? w[0] - 32 : w[0]);
            double v = 0.0;
            if (!read_number(w.substr(1), v))
                fail("malformed word '" + std::string(w) + "'");
            switch (letter) {
            case 'T':
                if (v < 0 || v > 1e6 || v != std::floor(v))
                    fail("tool number must be a whole number >= 0 (" + std::string(w) + ")");
                t.number = static_cast<int>(v);
                has_t = true;
                break;
            case 'P':
                if (!(std::abs(v) <= 1e6))
                    fail("pocket number out of range (" + std::string(w) + ")");
                t.pocket = static_cast<int>(v);
                break;
            case 'Z':
                t.length_mm = v * unit_mm;
                break;
            case 'D': // negative: cutter compensation on the other side (LinuxCNC)
                t.diameter_mm = v * unit_mm;
                break;
            default:
                if (std::string_view("XYABCUVWIJQR").find(letter) == std::string_view::npos)
                    fail("unknown word '" + std::string(w) + "' in the tool table");
                break;
            }
        }
        if (!has_t)
            fail("a tool table line without T (the tool number)");
        for (const ToolTableEntry& other : out)
            if (other.number == t.number)
                fail("tool T" + std::to_string(t.number) + " appears twice (also line " +
                     std::to_string(other.line) + ")");
        out.push_back(std::move(t));
    });
    return out;
}

} // namespace basso::gcode
