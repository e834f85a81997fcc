#include "source_file.hpp"
#include "line_reader.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <utility>

namespace basso::gcode::detail {

namespace {

bool is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// A quick look before cleaning the line: does its first word start with O?
bool may_be_oword(std::string_view line)
{
    std::size_t i = 0;
    auto blanks = [&] {
        while (i < line.size() && is_blank(line[i]))
            ++i;
    };
    blanks();
    if (i < line.size() && line[i] == '/') {
        ++i;
        blanks();
    }
    if (i < line.size() && (line[i] == 'n' || line[i] == 'N')) {
        ++i;
        while (i < line.size() &&
               (is_blank(line[i]) || line[i] == '.' || (line[i] >= '0' && line[i] <= '9')))
            ++i;
    }
    return i < line.size() && (line[i] == 'o' || line[i] == 'O');
}

constexpr std::pair<std::string_view, OKind> commands[] = {{"sub", OKind::sub},
                                                           {"endsub", OKind::endsub},
                                                           {"call", OKind::call},
                                                           {"do", OKind::do_},
                                                           {"while", OKind::while_},
                                                           {"repeat", OKind::repeat},
                                                           {"if", OKind::if_},
                                                           {"elseif", OKind::elseif},
                                                           {"else", OKind::else_},
                                                           {"endif", OKind::endif},
                                                           {"break", OKind::break_},
                                                           {"continue", OKind::continue_},
                                                           {"endwhile", OKind::endwhile},
                                                           {"endrepeat", OKind::endrepeat},
                                                           {"return", OKind::return_}};

} // namespace

std::size_t block_start(std::string_view clean)
{
    std::size_t i = 0;
    if (i < clean.size() && clean[i] == '/')
        ++i;
    if (i < clean.size() && clean[i] == 'n') {
        ++i;
        while (i < clean.size() && (clean[i] == '.' || (clean[i] >= '0' && clean[i] <= '9')))
            ++i;
    }
    return i;
}

bool read_oword(std::string_view clean, OLine& out)
{
    std::size_t i = block_start(clean);
    if (i >= clean.size() || clean[i] != 'o')
        return false;
    ++i;
    if (i < clean.size() && clean[i] == '<') {
        const std::size_t close = clean.find('>', i);
        if (close == std::string_view::npos) {
            out.kind = OKind::dynamic;
            return true;
        }
        out.label = std::string(clean.substr(i + 1, close - i - 1));
        i = close + 1;
    } else {
        const std::size_t start = i;
        while (i < clean.size() && clean[i] >= '0' && clean[i] <= '9')
            ++i;
        if (i == start || i - start > 9) {
            out.kind = OKind::dynamic;
            return true;
        }
        out.label = std::to_string(std::stol(std::string(clean.substr(start, i - start))));
    }
    out.kind = OKind::unknown;
    if (i == clean.size()) {
        out.kind = OKind::bare;
    } else {
        // LinuxCNC's order: the first command the text starts with.
        for (const auto& [word, kind] : commands)
            if (clean.substr(i, word.size()) == word) {
                out.kind = kind;
                i += word.size();
                break;
            }
    }
    out.rest = i;
    return true;
}

void SourceFile::scan()
{
    CleanLine clean;
    std::size_t pos = 0;
    int line = 0;
    while (pos <= text.size()) {
        const std::size_t newline = text.find('\n', pos);
        const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
        ++line;
        const std::string_view raw = text.substr(pos, end - pos);
        if (may_be_oword(raw)) {
            try {
                clean_line(raw, clean, name, line);
                OLine o;
                if (read_oword(clean.text, o)) {
                    o.pos = pos;
                    o.next = end + 1;
                    o.line = line;
                    olines.push_back(std::move(o));
                }
            } catch (const InputError&) {
                // reported when (if) the line runs
            }
        }
        if (newline == std::string_view::npos)
            break;
        pos = newline + 1;
    }
}

const OLine* SourceFile::find(std::size_t from, std::string_view label,
                              std::initializer_list<OKind> kinds) const
{
    auto it = std::lower_bound(olines.begin(), olines.end(), from,
                               [](const OLine& o, std::size_t p) { return o.pos < p; });
    for (; it != olines.end(); ++it)
        if (it->label == label && std::find(kinds.begin(), kinds.end(), it->kind) != kinds.end())
            return &*it;
    return nullptr;
}

} // namespace basso::gcode::detail
