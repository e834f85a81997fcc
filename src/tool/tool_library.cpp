#include "basso/tool/tool_library.hpp"

#include "basso/core/error.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string_view>

namespace basso::tool {

const ToolEntry* ToolLibrary::find(const std::string& name) const noexcept
{
    for (const ToolEntry& entry : m_entries)
        if (entry.name == name)
            return &entry;
    return nullptr;
}

const ToolEntry& ToolLibrary::at(const std::string& name, const std::string& source) const
{
    if (const ToolEntry* entry = find(name))
        return *entry;
    std::string known;
    for (const ToolEntry& entry : m_entries)
        known += (known.empty() ? "" : ", ") + entry.name;
    const std::string where = m_path.empty() ? std::string("the tool library") : m_path.string();
    throw InputError(
        source, "no tool named '" + name + "' in " + where +
                    (known.empty() ? std::string(" (it is empty)") : " (known: " + known + ")"));
}

void ToolLibrary::add(ToolEntry entry)
{
    if (find(entry.name))
        throw InputError(m_path.string(), entry.name, "duplicate tool name");
    m_entries.push_back(std::move(entry));
}

namespace {

constexpr std::array<std::string_view, 15> known_keys = {
    "name",  "shape",        "spec",           "diameter", "corner_radius",
    "angle", "tip_diameter", "flute_length",   "feed",     "plunge",
    "rpm",   "description",  "shank_diameter", "number",   "length"};

/// Reads one [[tool]] table; every error names the file, the line and the key.
class EntryReader {
public:
    EntryReader(const toml::table& table, const std::string& file) : m_table(table), m_file(file)
    {
        m_name = "#" + std::to_string(line_of(table));
    }

    ToolEntry read();

private:
    int line_of(const toml::node& node) const { return static_cast<int>(node.source().begin.line); }

    [[noreturn]] void fail(const toml::node& node, const std::string& problem) const
    {
        throw InputError(m_file, std::to_string(line_of(node)), problem);
    }

    std::optional<double> number(std::string_view key) const;
    std::optional<std::string> text(std::string_view key) const;
    double required(std::string_view key, std::string_view shape) const;
    Cutter make_cutter();

    const toml::table& m_table;
    std::string m_file;
    std::string m_name;
};

std::optional<double> EntryReader::number(std::string_view key) const
{
    const toml::node* node = m_table.get(key);
    if (!node)
        return std::nullopt;
    if (!node->is_number())
        fail(*node, "tool '" + m_name + "': key '" + std::string(key) + "' must be a number");
    const double value = node->value<double>().value_or(NAN);
    if (!std::isfinite(value) || value < 0.0)
        fail(*node,
             "tool '" + m_name + "': key '" + std::string(key) + "' must be a finite number >= 0");
    return value;
}

std::optional<std::string> EntryReader::text(std::string_view key) const
{
    const toml::node* node = m_table.get(key);
    if (!node)
        return std::nullopt;
    if (!node->is_string())
        fail(*node, "tool '" + m_name + "': key '" + std::string(key) + "' must be a string");
    return node->value<std::string>();
}

double EntryReader::required(std::string_view key, std::string_view shape) const
{
    if (auto value = number(key))
        return *value;
    fail(m_table, "tool '" + m_name + "': shape '" + std::string(shape) + "' needs key '" +
                      std::string(key) + "'");
}

Cutter EntryReader::make_cutter()
{
    const auto spec = text("spec");
    const auto shape = text("shape");
    if (spec && shape)
        fail(*m_table.get("spec"),
             "tool '" + m_name + "': give either 'spec' or 'shape', not both");
    if (spec)
        return parse_cutter_spec(*spec,
                                 m_file + ":" + std::to_string(line_of(*m_table.get("spec"))));
    if (!shape)
        fail(m_table, "tool '" + m_name + "': key 'shape' (or 'spec') is missing");
    const std::string& s = *shape;
    if (s == "flat")
        return Cutter::flat(required("diameter", s));
    if (s == "ball")
        return Cutter::ball(required("diameter", s));
    if (s == "bull")
        return Cutter::bull(required("diameter", s), required("corner_radius", s));
    if (s == "vbit")
        return Cutter::vbit(required("diameter", s), required("angle", s),
                            number("tip_diameter").value_or(0.0));
    if (s == "taper") {
        // "diameter" is accepted as the shank for symmetry with the other shapes.
        const double shank =
            number("shank_diameter").value_or(number("diameter").value_or(default_shank_diameter));
        return Cutter::tapered_ball(required("tip_diameter", s), required("angle", s), shank);
    }
    fail(*m_table.get("shape"), "tool '" + m_name + "': key 'shape' is '" + s +
                                    "' (expected flat, ball, bull, vbit or taper)");
}

ToolEntry EntryReader::read()
{
    for (const auto& [key, node] : m_table)
        if (std::find(known_keys.begin(), known_keys.end(), key.str()) == known_keys.end())
            fail(node, "unknown key '" + std::string(key.str()) + "' in a [[tool]]");
    const auto name = text("name");
    if (!name || name->empty())
        fail(m_table, "a [[tool]] has no key 'name'");
    m_name = *name;

    std::optional<Cutter> cutter;
    try {
        cutter = make_cutter();
    } catch (const InputError& e) {
        if (e.source() != "tool")
            throw;
        // A factory names only the parameter; say where it came from.
        fail(m_table, "tool '" + m_name + "': " + e.problem());
    }
    ToolEntry entry{m_name, *cutter, 0.0, 0.0, 0.0, 0.0, std::string(), 0, 0.0};
    entry.flute_length = number("flute_length").value_or(0.0);
    entry.cutter.set_flute_length(entry.flute_length);
    entry.feed = number("feed").value_or(0.0);
    entry.plunge = number("plunge").value_or(0.0);
    entry.rpm = number("rpm").value_or(0.0);
    entry.description = text("description").value_or(std::string());
    if (const auto number = this->number("number")) {
        if (*number != std::floor(*number) || *number < 1.0 || *number > 1e6)
            fail(*m_table.get("number"),
                 "tool '" + m_name + "': key 'number' must be a whole number from 1 (a T number)");
        entry.number = static_cast<int>(*number);
    }
    entry.length = number("length").value_or(0.0);
    return entry;
}

} // namespace

ToolLibrary load_tool_library(const std::filesystem::path& path)
{
    const std::string file = path.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(file, "cannot read the tool file (no such file)");
    toml::table root;
    try {
        root = toml::parse_file(file);
    } catch (const toml::parse_error& e) {
        throw InputError(file, std::to_string(e.source().begin.line), std::string(e.description()));
    }
    ToolLibrary library;
    library.set_path(path);
    for (const auto& [key, node] : root)
        if (key.str() != "tool")
            throw InputError(file, std::to_string(node.source().begin.line),
                             "unknown key '" + std::string(key.str()) +
                                 "' (tools are [[tool]] tables)");
    const toml::node* tools = root.get("tool");
    if (!tools)
        return library;
    const toml::array* array = tools->as_array();
    if (!array)
        throw InputError(file, std::to_string(tools->source().begin.line),
                         "key 'tool' must be an array of tables ([[tool]])");
    for (const toml::node& node : *array) {
        const toml::table* table = node.as_table();
        if (!table)
            throw InputError(file, std::to_string(node.source().begin.line),
                             "key 'tool' must be an array of tables ([[tool]])");
        ToolEntry entry = EntryReader(*table, file).read();
        if (library.find(entry.name))
            throw InputError(file, std::to_string(table->source().begin.line),
                             "duplicate tool name '" + entry.name + "'");
        library.add(std::move(entry));
    }
    return library;
}

ToolEntry resolve_tool(const std::string& spec_or_name, const ToolLibrary* library,
                       const std::string& source)
{
    if (spec_or_name.find(':') != std::string::npos)
        return ToolEntry{spec_or_name,
                         parse_cutter_spec(spec_or_name, source),
                         0.0,
                         0.0,
                         0.0,
                         0.0,
                         std::string(),
                         0,
                         0.0};
    if (!library)
        throw InputError(source, "'" + spec_or_name +
                                     "' is not a tool SPEC (e.g. ball:3.175) and no tool file "
                                     "(--tools) was given");
    return library->at(spec_or_name, source);
}

std::vector<ToolEntry> resolve_tool_list(const std::string& list, const ToolLibrary* library,
                                         const std::string& source)
{
    std::vector<ToolEntry> out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string item = list.substr(start, comma - start);
        if (item.empty())
            throw InputError(source, "'" + list + "' has an empty tool");
        out.push_back(resolve_tool(item, library, source));
        start = comma + 1;
    }
    return out;
}

} // namespace basso::tool
