#include "block_writer.hpp"

#include "basso/core/error.hpp"
#include "basso/gcode/number_format.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace basso::gcode::detail {

BlockWriter::BlockWriter(const Post& post) : m_post(post), m_next_number(post.line_numbers.start) {}

BlockWriter::BlockWriter(const Post& post, NumbersLater) : BlockWriter(post)
{
    m_numbers_later = post.line_numbers.enabled;
}

void BlockWriter::start_file(std::string& out)
{
    m_out = &out;
    m_next_number = m_post.line_numbers.start;
    m_lines = 0;
}

void BlockWriter::begin()
{
    m_line_start = m_out->size();
    m_first_word = true;
    if (!m_post.line_numbers.enabled || m_numbers_later)
        return;
    *m_out += m_post.line_numbers.prefix;
    char buffer[24];
    m_out->append(buffer, std::to_chars(buffer, buffer + sizeof buffer, m_next_number).ptr);
    m_first_word = false;
    m_next_number += m_post.line_numbers.step;
    if (m_next_number > m_post.line_numbers.max)
        m_next_number = m_post.line_numbers.start;
}

void BlockWriter::code(std::string_view text)
{
    if (text.empty())
        return; // a post may leave a code empty (e.g. no plane words)
    if (!m_first_word)
        *m_out += m_post.separator;
    m_first_word = false;
    *m_out += text;
}

void BlockWriter::word(char letter, std::int64_t q, int decimals)
{
    if (!m_first_word)
        *m_out += m_post.separator;
    m_first_word = false;
    *m_out += letter;
    append_quantized(*m_out, q, decimals, m_post.word(letter));
}

void BlockWriter::end()
{
    if (m_numbers_later)
        m_line_ends.push_back(m_out->size()); // its length is known once numbered
    else
        check_length();
    *m_out += m_post.end_of_line;
    ++m_lines;
}

void BlockWriter::append_piece(std::string_view text, const std::vector<std::size_t>& line_ends,
                               std::size_t lines)
{
    if (!m_post.line_numbers.enabled) {
        m_out->append(text);
        m_lines += lines;
        return;
    }
    std::size_t start = 0;
    for (const std::size_t line_end : line_ends) {
        begin();
        if (line_end > start) // what code() and word() would have written after the number
            *m_out += m_post.separator;
        m_out->append(text.substr(start, line_end - start));
        end();
        start = line_end + m_post.end_of_line.size();
    }
}

void BlockWriter::check_length() const
{
    const std::size_t length = m_out->size() - m_line_start;
    if (m_post.max_line_length > 0 && length > static_cast<std::size_t>(m_post.max_line_length))
        throw JobError("post '" + m_post.name + "': the line '" + m_out->substr(m_line_start) +
                       "' is longer than its max_line_length (" +
                       std::to_string(m_post.max_line_length) + ")");
}

std::string BlockWriter::comment_text(std::string_view text) const
{
    const Comments& c = m_post.comments;
    std::string clean;
    for (char ch : text) {
        if (ch == '\n' || ch == '\r' || ch == '\t')
            ch = ' ';
        if (auto it = c.substitute.find(ch); it != c.substitute.end())
            clean += it->second;
        else if (c.forbidden.find(ch) == std::string::npos && static_cast<unsigned char>(ch) >= 32)
            clean +=
                c.uppercase ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
    }
    std::size_t limit = c.max_length > 0 ? static_cast<std::size_t>(c.max_length) : clean.size();
    if (m_post.max_line_length > 0) {
        // Leave room for the syntax and a line number.
        const std::size_t overhead =
            c.prefix.size() + c.suffix.size() + (m_post.line_numbers.enabled ? 8 : 0);
        const std::size_t room = static_cast<std::size_t>(m_post.max_line_length);
        limit = std::min(limit, room > overhead ? room - overhead : 0);
    }
    if (clean.size() > limit)
        clean.resize(limit);
    return c.prefix + clean + c.suffix;
}

void BlockWriter::comment_line(std::string_view text)
{
    if (!m_post.comments.enabled)
        return;
    begin();
    code(comment_text(text));
    end();
}

bool BlockWriter::numbered(std::string_view text) const
{
    return std::none_of(m_post.line_numbers.skip.begin(), m_post.line_numbers.skip.end(),
                        [&](const std::string& p) { return !p.empty() && text.starts_with(p); });
}

void BlockWriter::template_line(std::string_view text)
{
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
        text.remove_suffix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
        text.remove_prefix(1);
    if (text.empty())
        return;
    if (numbered(text)) {
        begin();
    } else {
        m_line_start = m_out->size();
        m_first_word = true;
    }
    code(text);
    end();
}

} // namespace basso::gcode::detail
