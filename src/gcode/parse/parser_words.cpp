#include "parser_words.hpp"

#include "basso/core/error.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace basso::gcode::detail {

namespace {

bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::string printable(char c)
{
    if (std::isprint(static_cast<unsigned char>(c)))
        return std::string("'") + c + "'";
    static const char hex[] = "0123456789abcdef";
    const auto u = static_cast<unsigned char>(c);
    return std::string("byte 0x") + hex[u >> 4] + hex[u & 15];
}

class Scanner {
public:
    Scanner(std::string_view text, int line_number, const std::string& source)
        : m_text(text), m_line(line_number), m_source(source)
    {
    }

    Line run()
    {
        Line line;
        skip_blank();
        if (m_pos < m_text.size() && m_text[m_pos] == '%') {
            line.skip = true;
            return line;
        }
        if (m_pos < m_text.size() && m_text[m_pos] == '/')
            ++m_pos; // block delete switch off: the block runs
        while (next_word(line))
            ;
        return line;
    }

private:
    [[noreturn]] void fail(const std::string& problem) const
    {
        throw InputError(m_source, line_label(m_line), problem);
    }

    // Skips white space and comments; false at the end of the line.
    void skip_blank()
    {
        while (m_pos < m_text.size()) {
            const char c = m_text[m_pos];
            if (is_space(c)) {
                ++m_pos;
            } else if (c == '(') {
                const auto close = m_text.find(')', m_pos);
                if (close == std::string_view::npos)
                    fail("comment '(' is not closed on this line");
                if (m_text.substr(m_pos + 1, close - m_pos - 1).find('(') != std::string_view::npos)
                    fail("nested comment: '(' inside a comment"); // LinuxCNC refuses them too
                m_pos = close + 1;
            } else if (c == ';') {
                m_pos = m_text.size();
            } else {
                return;
            }
        }
    }

    bool next_word(Line& line)
    {
        skip_blank();
        if (m_pos >= m_text.size())
            return false;
        const char c = m_text[m_pos];
        if (!std::isalpha(static_cast<unsigned char>(c)))
            fail("unexpected character " + printable(c));
        Word word;
        word.letter = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        ++m_pos;
        std::string number = read_number(word.letter);
        word.text = std::string(1, word.letter) + number;
        char* end = nullptr;
        word.value = std::strtod(number.c_str(), &end);
        if (!std::isfinite(word.value))
            fail("number out of range in " + word.text);
        if (word.letter != 'N')
            line.words.push_back(std::move(word));
        return true;
    }

    // A number as RS274/NGC writes it: [+-] digits [. digits], spaces allowed
    // inside (LinuxCNC ignores them). No exponents: "1e3" is not G-code.
    std::string read_number(char letter)
    {
        std::string number;
        skip_spaces();
        if (m_pos < m_text.size() && (m_text[m_pos] == '+' || m_text[m_pos] == '-'))
            number += m_text[m_pos++];
        bool digits = false;
        bool point = false;
        for (;;) {
            skip_spaces();
            if (m_pos >= m_text.size())
                break;
            const char d = m_text[m_pos];
            if (std::isdigit(static_cast<unsigned char>(d))) {
                digits = true;
            } else if (d == '.' && !point) {
                point = true;
            } else {
                break;
            }
            number += d;
            ++m_pos;
        }
        if (!digits) {
            const std::string after =
                m_pos < m_text.size() ? " (found " + printable(m_text[m_pos]) + ")" : "";
            fail(std::string("word ") + letter + " has no number" + after);
        }
        if (number.size() > 64)
            fail(std::string("number of word ") + letter + " is too long");
        return number;
    }

    void skip_spaces()
    {
        while (m_pos < m_text.size() && is_space(m_text[m_pos]))
            ++m_pos;
    }

    std::string_view m_text;
    std::size_t m_pos = 0;
    int m_line;
    const std::string& m_source;
};

} // namespace

std::string line_label(int line_number)
{
    return "line " + std::to_string(line_number);
}

Line split_words(std::string_view line, int line_number, const std::string& source)
{
    return Scanner(line, line_number, source).run();
}

} // namespace basso::gcode::detail
