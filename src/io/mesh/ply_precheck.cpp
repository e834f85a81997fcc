// PLY checks before CGAL parses the file. CGAL's PLY reader trusts the
// header and the list counts in the body: a property before any element
// crashes it, an unknown type shifts every later value, and a corrupt list
// count resizes a buffer to billions of entries. So basso parses the header
// itself and walks the body once, checking that every element and list fits
// in the bytes that are left.
#include "mesh/polygon_soup.hpp"

#include "basso/core/error.hpp"

#include <charconv>
#include <sstream>
#include <string_view>

namespace basso::io::detail {

namespace {

enum class PlyEncoding { ascii, binary_le, binary_be };

struct PlyProperty {
    std::string name;
    bool list = false;
    int count_bytes = 0; // list only: size of the count
    bool count_signed = false;
    int value_bytes = 0; // size of a scalar or of a list item
    bool value_integer = false;
};

struct PlyElement {
    std::string name;
    std::size_t count = 0;
    std::vector<PlyProperty> properties;
};

struct PlyHeader {
    PlyEncoding encoding = PlyEncoding::ascii;
    std::vector<PlyElement> elements;
    std::size_t body = 0; // offset of the first byte after end_header
};

/// Bytes of a PLY scalar type, 0 if unknown; sets `is_signed` / `is_integer`.
int type_bytes(const std::string& type, bool& is_signed, bool& is_integer)
{
    struct Type {
        const char* a;
        const char* b;
        int bytes;
        bool is_signed;
        bool is_integer;
    };
    static const Type types[] = {
        {"char", "int8", 1, true, true},      {"uchar", "uint8", 1, false, true},
        {"short", "int16", 2, true, true},    {"ushort", "uint16", 2, false, true},
        {"int", "int32", 4, true, true},      {"uint", "uint32", 4, false, true},
        {"float", "float32", 4, true, false}, {"double", "float64", 8, true, false}};
    for (const Type& t : types)
        if (type == t.a || type == t.b) {
            is_signed = t.is_signed;
            is_integer = t.is_integer;
            return t.bytes;
        }
    return 0;
}

PlyProperty parse_property(std::istringstream& line, const std::string& where,
                           const std::string& source)
{
    std::string type;
    PlyProperty p;
    line >> type;
    bool is_signed = false;
    if (type == "list") {
        std::string count_type, value_type;
        line >> count_type >> value_type >> p.name;
        bool count_integer = false;
        p.list = true;
        p.count_bytes = type_bytes(count_type, p.count_signed, count_integer);
        p.value_bytes = type_bytes(value_type, is_signed, p.value_integer);
        if (!count_integer)
            p.count_bytes = 0;
    } else {
        line >> p.name;
        p.value_bytes = type_bytes(type, is_signed, p.value_integer);
    }
    if (!line || p.value_bytes == 0 || (p.list && p.count_bytes == 0))
        throw InputError(source, where, "PLY property with an unknown type or no name");
    return p;
}

void parse_header_line(const std::string& text, PlyHeader& header, const std::string& where,
                       const std::string& source)
{
    std::istringstream line(text);
    std::string keyword;
    line >> keyword;
    if (keyword == "element") {
        PlyElement element;
        std::string count;
        line >> element.name >> count;
        const char* end = count.data() + count.size();
        if (!line || std::from_chars(count.data(), end, element.count).ptr != end || count.empty())
            throw InputError(source, where, "PLY element needs a name and a count");
        header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
        if (header.elements.empty())
            throw InputError(source, where, "PLY property before any element");
        header.elements.back().properties.push_back(parse_property(line, where, source));
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
        throw InputError(source, where, "unknown PLY header line '" + keyword + "'");
    }
}

PlyHeader parse_header(const std::string& bytes, const std::string& source)
{
    PlyHeader header;
    std::size_t at = 0;
    for (int number = 1;; ++number) {
        const std::size_t eol = bytes.find('\n', at);
        if (eol == std::string::npos || number > 10000)
            throw InputError(source, "header", "PLY header has no end_header line");
        std::string text = bytes.substr(at, eol - at);
        if (!text.empty() && text.back() == '\r')
            text.pop_back();
        at = eol + 1;
        const std::string where = "line " + std::to_string(number);
        std::istringstream words(text);
        std::string first, second, third;
        words >> first >> second >> third;
        if (number == 1 && first != "ply")
            throw InputError(source, where, "not a PLY file (no 'ply' line)");
        if (number == 2) {
            if (first != "format" || third != "1.0")
                throw InputError(source, where, "unknown PLY format line '" + text + "'");
            if (second == "ascii")
                header.encoding = PlyEncoding::ascii;
            else if (second == "binary_little_endian")
                header.encoding = PlyEncoding::binary_le;
            else if (second == "binary_big_endian")
                header.encoding = PlyEncoding::binary_be;
            else
                throw InputError(source, where, "unknown PLY format '" + second + "'");
        } else if (first == "end_header") {
            header.body = at;
            return header;
        } else if (number > 2) {
            parse_header_line(text, header, where, source);
        }
    }
}

bool is_vertex(const PlyElement& e)
{
    return e.name == "vertex" || e.name == "vertices";
}
bool is_face(const PlyElement& e)
{
    return e.name == "face" || e.name == "faces";
}

const PlyProperty* find_property(const PlyElement& e, std::string_view name)
{
    for (const PlyProperty& p : e.properties)
        if (p.name == name)
            return &p;
    return nullptr;
}

/// What CGAL needs to read a soup: one vertex element with scalar x, y, z,
/// at most one face element with an int / uint list of vertex indices.
void check_elements(const PlyHeader& header, const std::string& source)
{
    int vertex_elements = 0, face_elements = 0;
    for (const PlyElement& e : header.elements) {
        if (e.properties.empty() && e.count > 0)
            throw InputError(source, "header", "PLY element '" + e.name + "' has no properties");
        if (is_vertex(e)) {
            ++vertex_elements;
            for (const char* axis : {"x", "y", "z"}) {
                const PlyProperty* p = find_property(e, axis);
                if (!p || p->list)
                    throw InputError(source, "header",
                                     std::string("PLY vertex has no scalar '") + axis + "'");
            }
        } else if (is_face(e)) {
            ++face_elements;
            const PlyProperty* p = find_property(e, "vertex_indices");
            if (!p)
                p = find_property(e, "vertex_index");
            if (!p || !p->list || !p->value_integer || p->value_bytes != 4)
                throw InputError(source, "header",
                                 "PLY face needs a list of int or uint 'vertex_indices'");
        }
    }
    if (vertex_elements != 1 || face_elements > 1)
        throw InputError(source, "header", "PLY file needs one vertex and one face element");
}

/// Walks the body token by token (ASCII) or byte by byte (binary).
class BodyWalker {
public:
    BodyWalker(const std::string& bytes, const PlyHeader& header, const std::string& source)
        : m_bytes(bytes), m_header(header), m_source(source), m_at(header.body)
    {
    }

    void walk()
    {
        for (const PlyElement& e : m_header.elements)
            for (std::size_t item = 0; item < e.count; ++item)
                for (const PlyProperty& p : e.properties)
                    walk_property(e, p);
    }

private:
    void walk_property(const PlyElement& e, const PlyProperty& p)
    {
        if (!p.list) {
            skip_value(e, p.value_bytes);
            return;
        }
        const std::size_t count = read_count(e, p);
        const std::size_t left = m_bytes.size() - m_at;
        // Each ASCII item takes at least a byte, each binary one its size.
        const std::size_t least = m_header.encoding == PlyEncoding::ascii ? 1 : p.value_bytes;
        if (count > left / least)
            fail(e, "list of " + std::to_string(count) + " items runs past the end");
        for (std::size_t i = 0; i < count; ++i)
            skip_value(e, p.value_bytes);
    }

    void skip_value(const PlyElement& e, int bytes)
    {
        if (m_header.encoding == PlyEncoding::ascii) {
            if (next_token().empty())
                fail(e, "file ends inside the element");
            return;
        }
        if (m_bytes.size() - m_at < static_cast<std::size_t>(bytes))
            fail(e, "file ends inside the element");
        m_at += static_cast<std::size_t>(bytes);
    }

    std::size_t read_count(const PlyElement& e, const PlyProperty& p)
    {
        if (m_header.encoding == PlyEncoding::ascii) {
            const std::string_view token = next_token();
            long long value = -1;
            const char* end = token.data() + token.size();
            const auto [ptr, ec] = std::from_chars(token.data(), end, value);
            if (ec != std::errc() || ptr != end || value < 0)
                fail(e, "list count '" + std::string(token) + "' is not a count");
            return static_cast<std::size_t>(value);
        }
        if (m_bytes.size() - m_at < static_cast<std::size_t>(p.count_bytes))
            fail(e, "file ends inside the element");
        std::uint64_t raw = 0;
        for (int i = 0; i < p.count_bytes; ++i) {
            const int k = m_header.encoding == PlyEncoding::binary_le ? p.count_bytes - 1 - i : i;
            raw = (raw << 8) |
                  static_cast<unsigned char>(m_bytes[m_at + static_cast<std::size_t>(k)]);
        }
        m_at += static_cast<std::size_t>(p.count_bytes);
        const std::uint64_t sign_bit = std::uint64_t{1} << (8 * p.count_bytes - 1);
        if (p.count_signed && (raw & sign_bit))
            fail(e, "negative list count");
        return static_cast<std::size_t>(raw);
    }

    std::string_view next_token()
    {
        auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
        while (m_at < m_bytes.size() && space(m_bytes[m_at]))
            ++m_at;
        const std::size_t start = m_at;
        while (m_at < m_bytes.size() && !space(m_bytes[m_at]))
            ++m_at;
        return std::string_view(m_bytes).substr(start, m_at - start);
    }

    [[noreturn]] void fail(const PlyElement& e, const std::string& problem) const
    {
        throw InputError(m_source, "element " + e.name, problem + " (truncated or corrupt)");
    }

    const std::string& m_bytes;
    const PlyHeader& m_header;
    const std::string& m_source;
    std::size_t m_at;
};

} // namespace

Expected precheck_ply(const std::string& bytes, const std::string& source)
{
    const PlyHeader header = parse_header(bytes, source);
    check_elements(header, source);
    BodyWalker(bytes, header, source).walk();
    Expected expected{MeshFormat::ply, 0, 0};
    for (const PlyElement& e : header.elements) {
        if (is_vertex(e))
            expected.vertices = e.count;
        if (is_face(e))
            expected.faces = e.count;
    }
    return expected;
}

} // namespace basso::io::detail
