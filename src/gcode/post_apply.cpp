#include "post_apply.hpp"

#include "basso/core/error.hpp"

#include <algorithm>

namespace basso::gcode {

Post::Post()
{
    for (char letter : std::string_view("XYZIJKRPQ"))
        word(letter).modal = letter == 'X' || letter == 'Y' || letter == 'Z';
    for (char letter : std::string_view("FSTHDNOM")) {
        word(letter).decimals_mm = 0;
        word(letter).decimals_inch = 0;
    }
    word('F').decimals_mm = 1;
    word('F').decimals_inch = 2;
    word('F').modal = true;
}

namespace detail {

namespace {

template <typename T> void get(const toml::node_view<const toml::node>& node, T& target)
{
    if (auto v = node.value<T>())
        target = *v;
}

void get_eol(const toml::table& t, Post& post)
{
    if (auto v = t["end_of_line"].value<std::string>())
        post.end_of_line = *v == "crlf" ? "\r\n" : *v == "cr" ? "\r" : "\n";
}

void get_format(const toml::table& t, NumberFormat& f)
{
    get(t["decimals_mm"], f.decimals_mm);
    get(t["decimals_inch"], f.decimals_inch);
    get(t["forced_decimal_point"], f.forced_decimal_point);
    get(t["trailing_zeros"], f.trailing_zeros);
    get(t["leading_zero"], f.leading_zero);
    get(t["scale"], f.scale);
    get(t["modal"], f.modal);
}

void get_words(const toml::table& t, Post& post)
{
    const toml::table* words = t["words"].as_table();
    if (!words)
        return;
    // "all" is not a letter: the schema accepts only letters, so a default
    // for every word is written per letter by the post author.
    for (const auto& [key, node] : *words)
        get_format(*node.as_table(), post.word(key.str()[0]));
}

std::vector<std::string> strings(const toml::node_view<const toml::node>& node)
{
    std::vector<std::string> out;
    if (const toml::array* array = node.as_array())
        for (const toml::node& n : *array)
            out.push_back(n.as_string()->get());
    return out;
}

bool contains(const std::vector<std::string>& list, const char* item)
{
    return std::find(list.begin(), list.end(), item) != list.end();
}

void get_lines_and_comments(const toml::table& t, Post& post)
{
    auto ln = t["line_numbers"];
    get(ln["enabled"], post.line_numbers.enabled);
    get(ln["prefix"], post.line_numbers.prefix);
    get(ln["start"], post.line_numbers.start);
    get(ln["step"], post.line_numbers.step);
    get(ln["max"], post.line_numbers.max);
    if (ln["skip"])
        post.line_numbers.skip = strings(ln["skip"]);
    auto c = t["comments"];
    get(c["enabled"], post.comments.enabled);
    get(c["prefix"], post.comments.prefix);
    get(c["suffix"], post.comments.suffix);
    get(c["forbidden"], post.comments.forbidden);
    get(c["max_length"], post.comments.max_length);
    get(c["uppercase"], post.comments.uppercase);
    if (const toml::table* sub = c["substitute"].as_table())
        for (const auto& [key, node] : *sub)
            post.comments.substitute[key.str()[0]] = node.as_string()->get();
}

void get_templates_and_codes(const toml::table& t, Post& post)
{
    auto tp = t["templates"];
    Templates& m = post.templates;
    get(tp["header"], m.header);
    get(tp["footer"], m.footer);
    get(tp["tool_change"], m.tool_change);
    get(tp["spindle_cw"], m.spindle_cw);
    get(tp["spindle_ccw"], m.spindle_ccw);
    get(tp["spindle_off"], m.spindle_off);
    get(tp["coolant_flood"], m.coolant_flood);
    get(tp["coolant_mist"], m.coolant_mist);
    get(tp["coolant_off"], m.coolant_off);
    get(tp["operation_start"], m.operation_start);
    get(tp["operation_end"], m.operation_end);
    auto cd = t["codes"];
    Codes& c = post.codes;
    get(cd["rapid"], c.rapid);
    get(cd["line"], c.line);
    get(cd["arc_cw"], c.arc_cw);
    get(cd["arc_ccw"], c.arc_ccw);
    get(cd["spline"], c.spline);
    get(cd["plane_xy"], c.plane_xy);
    get(cd["plane_xz"], c.plane_xz);
    get(cd["plane_yz"], c.plane_yz);
    get(cd["dwell"], c.dwell);
}

void get_motion(const toml::table& t, Post& post)
{
    auto a = t["arcs"];
    if (auto mode = a["mode"].value<std::string>())
        post.arcs.mode = *mode == "none" ? ArcMode::none : *mode == "r" ? ArcMode::r : ArcMode::ijk;
    if (a["planes"]) {
        const auto planes = strings(a["planes"]);
        post.arcs.plane_xy = contains(planes, "xy");
        post.arcs.plane_xz = contains(planes, "xz");
        post.arcs.plane_yz = contains(planes, "yz");
    }
    get(a["helical"], post.arcs.helical);
    get(a["max_sweep_deg"], post.arcs.max_sweep_deg);
    get(a["min_radius_mm"], post.arcs.min_radius_mm);
    get(a["max_radius_mm"], post.arcs.max_radius_mm);
    get(a["tolerance_mm"], post.arcs.tolerance_mm);
    get(a["linearize_tolerance_mm"], post.arcs.linearize_tolerance_mm);
    auto s = t["splines"];
    if (auto mode = s["mode"].value<std::string>())
        post.splines.mode = *mode == "g5" ? SplineMode::g5 : SplineMode::none;
    get(s["linearize_tolerance_mm"], post.splines.linearize_tolerance_mm);
    auto b = t["blending"];
    get(b["enabled"], post.blending.enabled);
    get(b["word"], post.blending.word);
    get(b["letter"], post.blending.letter);
    get(b["tolerance_mm"], post.blending.tolerance_mm);
    auto d = t["dwell"];
    get(d["letter"], post.dwell.letter);
    if (auto units = d["units"].value<std::string>())
        post.dwell.units =
            *units == "milliseconds" ? DwellUnits::milliseconds : DwellUnits::seconds;
    get(d["decimals"], post.dwell.decimals);
    auto machine = t["machine"];
    get(machine["rapid_mm_min"], post.machine.rapid_mm_min);
    get(machine["acceleration_mm_s2"], post.machine.acceleration_mm_s2);
    get(machine["junction_deviation_mm"], post.machine.junction_deviation_mm);
    if (t["modal"]["groups"]) {
        const auto groups = strings(t["modal"]["groups"]);
        post.modal_motion = contains(groups, "motion");
        post.modal_plane = contains(groups, "plane");
    }
}

void check_consistent(const Post& post, const std::string& file)
{
    if (post.line_numbers.max < post.line_numbers.start)
        throw InputError(file, "line_numbers.max", "must not be below line_numbers.start");
    if (post.arcs.mode == ArcMode::r && post.arcs.max_sweep_deg > 180.0)
        throw InputError(file, "arcs.max_sweep_deg",
                         "R arcs are ambiguous beyond 180 degrees; use at most 180");
    if (post.arcs.min_radius_mm >= post.arcs.max_radius_mm)
        throw InputError(file, "arcs.min_radius_mm", "must be below arcs.max_radius_mm");
    for (const auto& [key, letter] : {std::pair{"dwell.letter", &post.dwell.letter},
                                      std::pair{"blending.letter", &post.blending.letter}})
        if (letter->size() != 1 || (*letter)[0] < 'A' || (*letter)[0] > 'Z')
            throw InputError(file, key, "must be one capital letter");
    if (post.extension.empty() || post.extension.find('/') != std::string::npos)
        throw InputError(file, "extension", "must be a file extension such as \"nc\"");
}

} // namespace

void apply_post_table(const toml::table& t, Post& post, const std::string& file)
{
    get(t["name"], post.name);
    get(t["description"], post.description);
    get(t["extension"], post.extension);
    get_eol(t, post);
    get(t["separator"], post.separator);
    get(t["program_end"], post.program_end);
    get(t["program_number"], post.program_number);
    get(t["max_line_length"], post.max_line_length);
    get(t["tool_changes"], post.tool_changes);
    if (auto out = t["units"]["output"].value<std::string>())
        post.units = *out == "inch" ? OutputUnits::inch : OutputUnits::mm;
    get(t["units"]["mm_word"], post.mm_word);
    get(t["units"]["inch_word"], post.inch_word);
    get_words(t, post);
    get_lines_and_comments(t, post);
    get_templates_and_codes(t, post);
    get_motion(t, post);
    check_consistent(post, file);
}

} // namespace detail
} // namespace basso::gcode
