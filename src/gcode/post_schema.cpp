#include "post_schema.hpp"

#include "template.hpp"

#include "basso/core/error.hpp"
#include "basso/gcode/post.hpp"

#include <algorithm>
#include <string_view>
#include <vector>

namespace basso::gcode::detail {

namespace {

enum class Kind { string, integer, number, boolean, string_array, table };

struct KeySpec {
    std::string_view key; ///< dotted; "*" matches any one segment
    Kind kind;
    std::vector<std::string_view> choices = {}; ///< allowed string values (empty: any)
    double min = -1e300;                        ///< numeric range, inclusive
    double max = 1e300;
};

constexpr double tiny = 1e-9;

const std::vector<KeySpec>& schema()
{
    static const std::vector<KeySpec> keys = {
        {"name", Kind::string},
        {"description", Kind::string},
        {"extension", Kind::string},
        {"end_of_line", Kind::string, {"lf", "crlf", "cr"}},
        {"inherits", Kind::string},
        {"separator", Kind::string},
        {"program_end", Kind::string},
        {"program_number", Kind::integer, {}, 0, 99999999},
        {"max_line_length", Kind::integer, {}, 0, 100000},
        {"tool_changes", Kind::boolean},
        {"units", Kind::table},
        {"units.output", Kind::string, {"mm", "inch"}},
        {"units.mm_word", Kind::string},
        {"units.inch_word", Kind::string},
        {"words", Kind::table},
        {"words.*", Kind::table},
        {"words.*.decimals_mm", Kind::integer, {}, 0, 9},
        {"words.*.decimals_inch", Kind::integer, {}, 0, 9},
        {"words.*.forced_decimal_point", Kind::boolean},
        {"words.*.trailing_zeros", Kind::boolean},
        {"words.*.leading_zero", Kind::boolean},
        {"words.*.scale", Kind::number, {}, tiny, 1e9},
        {"words.*.modal", Kind::boolean},
        {"modal", Kind::table},
        {"modal.groups", Kind::string_array, {"motion", "plane"}},
        {"line_numbers", Kind::table},
        {"line_numbers.enabled", Kind::boolean},
        {"line_numbers.prefix", Kind::string},
        {"line_numbers.start", Kind::integer, {}, 0, 1e9},
        {"line_numbers.step", Kind::integer, {}, 1, 1e6},
        {"line_numbers.max", Kind::integer, {}, 1, 1e12},
        {"line_numbers.skip", Kind::string_array},
        {"comments", Kind::table},
        {"comments.enabled", Kind::boolean},
        {"comments.prefix", Kind::string},
        {"comments.suffix", Kind::string},
        {"comments.forbidden", Kind::string},
        {"comments.substitute", Kind::table},
        {"comments.substitute.*", Kind::string},
        {"comments.max_length", Kind::integer, {}, 0, 1e6},
        {"comments.uppercase", Kind::boolean},
        {"templates", Kind::table},
        {"codes", Kind::table},
        {"arcs", Kind::table},
        {"arcs.mode", Kind::string, {"none", "ijk", "r"}},
        {"arcs.planes", Kind::string_array, {"xy", "xz", "yz"}},
        {"arcs.helical", Kind::boolean},
        {"arcs.max_sweep_deg", Kind::number, {}, 1, 360},
        {"arcs.min_radius_mm", Kind::number, {}, 0, 1e9},
        {"arcs.max_radius_mm", Kind::number, {}, tiny, 1e9},
        {"arcs.tolerance_mm", Kind::number, {}, tiny, 10},
        {"arcs.linearize_tolerance_mm", Kind::number, {}, tiny, 10},
        {"splines", Kind::table},
        {"splines.mode", Kind::string, {"none", "g5"}},
        {"splines.linearize_tolerance_mm", Kind::number, {}, tiny, 10},
        {"blending", Kind::table},
        {"blending.enabled", Kind::boolean},
        {"blending.word", Kind::string},
        {"blending.letter", Kind::string},
        {"blending.tolerance_mm", Kind::number, {}, 0, 100},
        {"dwell", Kind::table},
        {"dwell.letter", Kind::string},
        {"dwell.units", Kind::string, {"seconds", "milliseconds"}},
        {"dwell.decimals", Kind::integer, {}, 0, 9},
        {"machine", Kind::table},
        {"machine.rapid_mm_min", Kind::number, {}, tiny, 1e7},
        {"machine.acceleration_mm_s2", Kind::number, {}, tiny, 1e7},
        {"machine.junction_deviation_mm", Kind::number, {}, tiny, 100},
    };
    return keys;
}

const std::vector<std::string_view> template_names = {
    "header",      "footer",          "tool_change",   "spindle_cw",
    "spindle_ccw", "spindle_off",     "coolant_flood", "coolant_mist",
    "coolant_off", "operation_start", "operation_end"};
const std::vector<std::string_view> code_names = {
    "rapid", "line", "arc_cw", "arc_ccw", "spline", "plane_xy", "plane_xz", "plane_yz", "dwell"};

bool matches(std::string_view pattern, std::string_view key)
{
    while (!pattern.empty() || !key.empty()) {
        const std::size_t pe = std::min(pattern.find('.'), pattern.size());
        const std::size_t ke = std::min(key.find('.'), key.size());
        if (pattern.empty() || key.empty())
            return false;
        if (pattern.substr(0, pe) != "*" && pattern.substr(0, pe) != key.substr(0, ke))
            return false;
        pattern.remove_prefix(std::min(pe + 1, pattern.size()));
        key.remove_prefix(std::min(ke + 1, key.size()));
    }
    return true;
}

const char* kind_name(Kind kind)
{
    switch (kind) {
    case Kind::string:
        return "a string";
    case Kind::integer:
        return "an integer";
    case Kind::number:
        return "a number";
    case Kind::boolean:
        return "true or false";
    case Kind::string_array:
        return "an array of strings";
    case Kind::table:
        return "a table";
    }
    return "?";
}

bool has_kind(const toml::node& node, Kind kind)
{
    switch (kind) {
    case Kind::string:
        return node.is_string();
    case Kind::integer:
        return node.is_integer();
    case Kind::number:
        return node.is_integer() || node.is_floating_point();
    case Kind::boolean:
        return node.is_boolean();
    case Kind::table:
        return node.is_table();
    case Kind::string_array: {
        const toml::array* array = node.as_array();
        return array && std::all_of(array->begin(), array->end(),
                                    [](const toml::node& n) { return n.is_string(); });
    }
    }
    return false;
}

std::string format_bound(double v)
{
    if (v == tiny)
        return "0 (exclusive)";
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.')
        s.pop_back();
    return s;
}

std::string choice_list(const std::vector<std::string_view>& choices)
{
    std::string out;
    for (std::string_view c : choices)
        out += (out.empty() ? "" : ", ") + std::string(c);
    return out;
}

void check_choices(const toml::node& node, const KeySpec& spec, const std::string& file,
                   const std::string& key)
{
    if (spec.choices.empty())
        return;
    auto check = [&](std::string_view value) {
        if (std::find(spec.choices.begin(), spec.choices.end(), value) == spec.choices.end())
            throw InputError(file, key,
                             "'" + std::string(value) + "' is not one of " +
                                 choice_list(spec.choices));
    };
    if (const auto* s = node.as_string())
        check(s->get());
    else if (const toml::array* array = node.as_array())
        for (const toml::node& n : *array)
            check(n.as_string()->get());
}

void check_range(const toml::node& node, const KeySpec& spec, const std::string& file,
                 const std::string& key)
{
    const auto value = node.value<double>();
    if (!value)
        return;
    if (!(*value >= spec.min && *value <= spec.max))
        throw InputError(file, key,
                         "must be between " + format_bound(spec.min) + " and " +
                             format_bound(spec.max));
}

void check_template(const toml::node& node, const std::string& file, const std::string& key,
                    std::string_view name)
{
    if (!node.is_string())
        throw InputError(file, key, "must be a string");
    std::vector<std::string> names;
    std::string problem;
    if (!placeholder_names(node.as_string()->get(), names, problem))
        throw InputError(file, key, problem);
    const std::vector<std::string>& allowed = template_placeholders(std::string(name));
    for (const std::string& n : names)
        if (std::find(allowed.begin(), allowed.end(), n) == allowed.end())
            throw InputError(file, key, "unknown placeholder {" + n + "}");
}

void check_named_strings(const toml::table& table, const std::string& file,
                         const std::string& prefix, const std::vector<std::string_view>& names,
                         bool is_template)
{
    for (const auto& [k, node] : table) {
        const std::string key = prefix + "." + std::string(k.str());
        if (std::find(names.begin(), names.end(), k.str()) == names.end())
            throw InputError(file, key, "unknown key (known: " + choice_list(names) + ")");
        if (is_template)
            check_template(node, file, key, k.str());
        else if (!node.is_string())
            throw InputError(file, key, "must be a string");
    }
}

void check_word_letter(std::string_view letter, const std::string& file, const std::string& key)
{
    if (letter.size() != 1 || letter[0] < 'A' || letter[0] > 'Z')
        throw InputError(file, key, "a word is one capital letter (X, F, S, ...)");
}

void validate_table(const toml::table& table, const std::string& file, const std::string& prefix)
{
    for (const auto& [k, node] : table) {
        const std::string key =
            prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        if (key == "templates" || key == "codes") {
            if (!node.is_table())
                throw InputError(file, key, "must be a table");
            check_named_strings(*node.as_table(), file, key,
                                key == "templates" ? template_names : code_names,
                                key == "templates");
            continue;
        }
        const auto& keys = schema();
        auto spec = std::find_if(keys.begin(), keys.end(),
                                 [&](const KeySpec& s) { return matches(s.key, key); });
        if (spec == keys.end())
            throw InputError(file, key, "unknown key");
        if (!has_kind(node, spec->kind))
            throw InputError(file, key, std::string("must be ") + kind_name(spec->kind));
        check_choices(node, *spec, file, key);
        check_range(node, *spec, file, key);
        if (prefix == "words")
            check_word_letter(k.str(), file, key);
        // The arc fit assumes geometry words are written unscaled.
        if (prefix.starts_with("words.") && k.str() == "scale" && prefix != "words.F" &&
            prefix != "words.S")
            throw InputError(file, key, "scale is allowed for F and S only");
        if (prefix == "comments.substitute" && k.str().size() != 1)
            throw InputError(file, key, "a substitute is given for one character");
        if (const toml::table* sub = node.as_table())
            validate_table(*sub, file, key);
    }
}

} // namespace

void validate_post_table(const toml::table& table, const std::string& file)
{
    validate_table(table, file, "");
}

} // namespace basso::gcode::detail
