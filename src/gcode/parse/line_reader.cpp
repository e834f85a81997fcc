#include "line_reader.hpp"
#include "parser_words.hpp"

#include "basso/core/error.hpp"

#include <charconv>
#include <cmath>
#include <numbers>

namespace basso::gcode::detail {

namespace {

bool is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

bool is_digit(char c)
{
    return c >= '0' && c <= '9';
}

std::string shown(char c)
{
    if (c >= 0x20 && c < 0x7f)
        return std::string("'") + c + "'";
    static const char hex[] = "0123456789abcdef";
    const auto u = static_cast<unsigned char>(c);
    return std::string("byte 0x") + hex[u >> 4] + hex[u & 15];
}

// LinuxCNC converts angles with M_PIl, in long double: so does this, so
// that FIX[SIN[..]] and the like round the same way.
constexpr long double pi_l = std::numbers::pi_v<long double>;

double to_degrees(double radians)
{
    return static_cast<double>((radians * 180.0) / pi_l);
}

long double to_radians(double degrees)
{
    return (degrees * pi_l) / 180.0L;
}

// Operators by precedence level (LinuxCNC's precedence(): 2 logic,
// 3 comparison, 4 plus-like, 5 times-like, 6 power), all left-associative.
struct Operator {
    std::string_view text;
    int level;
};
constexpr Operator operators[] = {{"**", 5}, {"*", 4},  {"/", 4},   {"mod", 4}, {"+", 3},
                                  {"-", 3},  {"eq", 2}, {"ne", 2},  {"gt", 2},  {"ge", 2},
                                  {"lt", 2}, {"le", 2}, {"and", 1}, {"or", 1},  {"xor", 1}};

// EQ and NE as LinuxCNC 2.9 (Debian 12's rs274) compares: within its
// TOLERANCE_EQUAL of 0.0001; LE and GE compare exactly there.
bool close_enough(double a, double b)
{
    return std::fabs(a - b) < 1e-4;
}

} // namespace

void clean_line(std::string_view raw, CleanLine& out, const std::string& source, int line)
{
    out.text.clear();
    out.percent = false;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        const char c = raw[i];
        if (is_blank(c))
            continue;
        if (c == ';')
            break;
        if (c == '\0')
            throw InputError(source, line_label(line), "NUL byte in the program");
        if (c == '(') {
            const std::size_t close = raw.find(')', i);
            if (close == std::string_view::npos)
                throw InputError(source, line_label(line),
                                 "comment '(' is not closed on this line");
            if (raw.substr(i + 1, close - i - 1).find('(') != std::string_view::npos)
                throw InputError(source, line_label(line),
                                 "nested comment: '(' inside a comment"); // LinuxCNC refuses them
            i = close;
            continue;
        }
        out.text += c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
    }
    out.percent = !out.text.empty() && out.text[0] == '%';
}

void LineReader::fail(const std::string& problem) const
{
    throw InputError(m_source, line_label(m_line), problem);
}

bool LineReader::accept(std::string_view word)
{
    if (m_text.substr(m_pos, word.size()) != word)
        return false;
    m_pos += word.size();
    return true;
}

double LineReader::real_value(char what)
{
    if (++m_depth > 200)
        fail("expression nested too deeply");
    const char c = peek();
    double v;
    if (c == '[')
        v = expression();
    else if (c == '#')
        v = parameter();
    else if (c == '-' || c == '+') {
        ++m_pos;
        v = c == '-' ? -real_value(what) : real_value(what);
    } else if (c >= 'a' && c <= 'z')
        v = function(what);
    else
        v = number(what);
    --m_depth;
    return v;
}

double LineReader::number(char what)
{
    const std::size_t start = m_pos;
    bool digits = false, point = false;
    for (; !at_end(); ++m_pos) {
        const char d = m_text[m_pos];
        if (is_digit(d))
            digits = true;
        else if (d == '.' && !point)
            point = true;
        else
            break;
    }
    const std::string of = what >= 'a' && what <= 'z'
                               ? std::string("word ") + static_cast<char>(what - 'a' + 'A')
                           : what == '#' ? std::string("parameter number")
                                         : std::string("expression");
    if (!digits) {
        const std::string after = at_end() ? "" : " (found " + shown(peek()) + ")";
        fail(of + " has no number" + after);
    }
    if (m_pos - start > 64)
        fail("number of " + of + " is too long");
    double v = 0.0;
    std::from_chars(m_text.data() + start, m_text.data() + m_pos, v, std::chars_format::fixed);
    if (!std::isfinite(v))
        fail("number out of range in " + of);
    return v;
}

double LineReader::expression()
{
    ++m_pos; // '['
    const double v = binary(1);
    if (peek() != ']')
        fail(at_end() ? "expression: ']' missing"
                      : "expression: unknown operator at " + shown(peek()));
    ++m_pos;
    return v;
}

// The operator at the cursor (an index into `operators`), or -1: one look at
// its first letter, as expressions are read for every word of a loop's body.
static int operator_at(std::string_view t)
{
    const auto is = [&](std::string_view word) { return t.substr(0, word.size()) == word; };
    switch (t.empty() ? '\0' : t[0]) {
    case '*':
        return is("**") ? 0 : 1;
    case '/':
        return 2;
    case 'm':
        return is("mod") ? 3 : -1;
    case '+':
        return 4;
    case '-':
        return 5;
    case 'e':
        return is("eq") ? 6 : -1;
    case 'n':
        return is("ne") ? 7 : -1;
    case 'g':
        return is("gt") ? 8 : is("ge") ? 9 : -1;
    case 'l':
        return is("lt") ? 10 : is("le") ? 11 : -1;
    case 'a':
        return is("and") ? 12 : -1;
    case 'o':
        return is("or") ? 13 : -1;
    case 'x':
        return is("xor") ? 14 : -1;
    default:
        return -1;
    }
}

int LineReader::binary_operator(int level)
{
    const int op = operator_at(m_text.substr(m_pos));
    if (op < 0 || operators[op].level != level)
        return -1;
    m_pos += operators[op].text.size();
    return op;
}

double LineReader::binary(int level)
{
    if (level > 5)
        return real_value('[');
    double left = binary(level + 1);
    for (int op; (op = binary_operator(level)) >= 0;) {
        const double right = binary(level + 1);
        switch (op) { // the order of `operators`
        case 0:
            if (left < 0.0 && std::floor(right) != right)
                fail("attempt to raise a negative number to a non-integer power");
            left = std::pow(left, right);
            break;
        case 1:
            left *= right;
            break;
        case 2:
            if (right == 0.0)
                fail("attempt to divide by zero");
            left /= right;
            break;
        case 3:
            left = std::fmod(left, right);
            if (left < 0.0)
                left += std::fabs(right); // LinuxCNC: always a positive answer
            break;
        case 4:
            left += right;
            break;
        case 5:
            left -= right;
            break;
        case 6:
            left = close_enough(left, right) ? 1.0 : 0.0;
            break;
        case 7:
            left = close_enough(left, right) ? 0.0 : 1.0;
            break;
        case 8:
            left = left > right ? 1.0 : 0.0;
            break;
        case 9:
            left = left >= right ? 1.0 : 0.0;
            break;
        case 10:
            left = left < right ? 1.0 : 0.0;
            break;
        case 11:
            left = left <= right ? 1.0 : 0.0;
            break;
        case 12:
            left = left != 0.0 && right != 0.0 ? 1.0 : 0.0;
            break;
        case 13:
            left = left != 0.0 || right != 0.0 ? 1.0 : 0.0;
            break;
        default:
            left = (left != 0.0) != (right != 0.0) ? 1.0 : 0.0;
            break;
        }
    }
    if (!std::isfinite(left))
        fail("expression value is not finite");
    return left;
}

double LineReader::function(char what)
{
    static constexpr std::string_view names[] = {"abs", "acos", "asin", "atan",  "cos",
                                                 "exp", "fix",  "fup",  "round", "ln",
                                                 "sin", "sqrt", "tan",  "exists"};
    std::string_view name;
    for (const std::string_view n : names)
        if (m_text.substr(m_pos, n.size()) == n && n.size() > name.size())
            name = n;
    if (name.empty())
        number(what); // "word X has no number (found 'u')"
    m_pos += name.size();
    if (peek() != '[')
        fail("function " + std::string(name) + " needs an argument in [ ]");
    if (name == "exists") {
        if (m_text.substr(m_pos, 3) != "[#<")
            fail("exists needs a named parameter: exists[#<name>]");
        m_pos += 2;
        const std::string_view n = this->name();
        if (peek() != ']')
            fail("exists: ']' missing");
        ++m_pos;
        return m_parameters.exists(n) ? 1.0 : 0.0;
    }
    const double x = expression();
    if (name == "atan") {
        if (peek() != '/' || m_text.substr(m_pos + 1, 1) != "[")
            fail("atan needs two arguments: atan[y]/[x]");
        ++m_pos;
        return to_degrees(std::atan2(x, expression()));
    }
    if (name == "abs")
        return std::fabs(x);
    if (name == "acos" || name == "asin") {
        if (x < -1.0 || x > 1.0)
            fail("argument to " + std::string(name) + " out of range");
        return to_degrees(name == "acos" ? std::acos(x) : std::asin(x));
    }
    if (name == "cos")
        return static_cast<double>(std::cos(to_radians(x)));
    if (name == "sin")
        return static_cast<double>(std::sin(to_radians(x)));
    if (name == "tan")
        return static_cast<double>(std::tan(to_radians(x)));
    if (name == "exp")
        return std::exp(x);
    if (name == "fix")
        return std::floor(x);
    if (name == "fup")
        return std::ceil(x);
    if (name == "round")
        return x < 0.0 ? std::ceil(x - 0.5) : std::floor(x + 0.5);
    if (name == "ln") {
        if (x <= 0.0)
            fail("zero or negative argument to ln");
        return std::log(x);
    }
    if (x < 0.0)
        fail("negative argument to sqrt");
    return std::sqrt(x);
}

std::string_view LineReader::name()
{
    const std::size_t close = m_text.find('>', m_pos);
    if (close == std::string_view::npos)
        fail("named parameter: '>' missing");
    const std::string_view n = m_text.substr(m_pos + 1, close - m_pos - 1);
    if (n.empty())
        fail("named parameter with an empty name");
    m_pos = close + 1;
    return n;
}

double LineReader::parameter()
{
    ++m_pos; // '#'
    if (peek() == '<')
        return m_parameters.named(name());
    return m_parameters.numbered(parameter_index());
}

int LineReader::parameter_index()
{
    const int index = integer_value('#');
    if (index < 1 || index >= max_parameter)
        fail("parameter number out of range (#" + std::to_string(index) + ")");
    return index;
}

int LineReader::integer_value(char what)
{
    const double v = real_value(what);
    if (!(std::fabs(v) < 2.0e9))
        fail("value out of range for a whole number");
    double whole = std::floor(v);
    if (v - whole > 0.9999)
        whole = std::ceil(v);
    else if (v - whole > 0.0001)
        fail("non-integer value for an integer (" + std::to_string(v) + ")");
    return static_cast<int>(whole);
}

} // namespace basso::gcode::detail
