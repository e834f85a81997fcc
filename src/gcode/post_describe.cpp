// describe_post: a resolved post back to TOML, for `basso posts --show` and
// for users who want a complete file to start from.
#include "basso/gcode/post.hpp"

#include <toml++/toml.h>

#include <sstream>

namespace basso::gcode {

namespace {

toml::array string_array(const std::vector<std::string>& items)
{
    toml::array array;
    for (const std::string& s : items)
        array.push_back(s);
    return array;
}

toml::table words_table(const Post& post)
{
    toml::table words;
    for (char letter : std::string_view("FIJKPQRSTXYZ")) {
        const NumberFormat& f = post.word(letter);
        toml::table t{{"decimals_mm", f.decimals_mm},
                      {"decimals_inch", f.decimals_inch},
                      {"forced_decimal_point", f.forced_decimal_point},
                      {"trailing_zeros", f.trailing_zeros},
                      {"leading_zero", f.leading_zero},
                      {"modal", f.modal}};
        if (letter == 'F' || letter == 'S')
            t.insert("scale", f.scale);
        words.insert(std::string(1, letter), std::move(t));
    }
    return words;
}

toml::table text_tables(const Post& post, toml::table& codes)
{
    const Templates& t = post.templates;
    const Codes& c = post.codes;
    codes =
        toml::table{{"rapid", c.rapid},       {"line", c.line},         {"arc_cw", c.arc_cw},
                    {"arc_ccw", c.arc_ccw},   {"spline", c.spline},     {"plane_xy", c.plane_xy},
                    {"plane_xz", c.plane_xz}, {"plane_yz", c.plane_yz}, {"dwell", c.dwell}};
    return toml::table{{"header", t.header},
                       {"footer", t.footer},
                       {"tool_change", t.tool_change},
                       {"spindle_cw", t.spindle_cw},
                       {"spindle_ccw", t.spindle_ccw},
                       {"spindle_off", t.spindle_off},
                       {"coolant_flood", t.coolant_flood},
                       {"coolant_mist", t.coolant_mist},
                       {"coolant_off", t.coolant_off},
                       {"operation_start", t.operation_start},
                       {"operation_end", t.operation_end}};
}

toml::table motion_table(const Post& post, toml::table& splines, toml::table& blending,
                         toml::table& dwell)
{
    const Arcs& a = post.arcs;
    std::vector<std::string> planes;
    if (a.plane_xy)
        planes.push_back("xy");
    if (a.plane_xz)
        planes.push_back("xz");
    if (a.plane_yz)
        planes.push_back("yz");
    splines = toml::table{{"mode", post.splines.mode == SplineMode::g5 ? "g5" : "none"},
                          {"linearize_tolerance_mm", post.splines.linearize_tolerance_mm}};
    blending = toml::table{{"enabled", post.blending.enabled},
                           {"word", post.blending.word},
                           {"letter", post.blending.letter},
                           {"tolerance_mm", post.blending.tolerance_mm}};
    dwell = toml::table{
        {"letter", post.dwell.letter},
        {"units", post.dwell.units == DwellUnits::milliseconds ? "milliseconds" : "seconds"},
        {"decimals", post.dwell.decimals}};
    return toml::table{{"mode", a.mode == ArcMode::none ? "none"
                                : a.mode == ArcMode::r  ? "r"
                                                        : "ijk"},
                       {"planes", string_array(planes)},
                       {"helical", a.helical},
                       {"max_sweep_deg", a.max_sweep_deg},
                       {"min_radius_mm", a.min_radius_mm},
                       {"max_radius_mm", a.max_radius_mm},
                       {"tolerance_mm", a.tolerance_mm},
                       {"linearize_tolerance_mm", a.linearize_tolerance_mm}};
}

toml::table lines_and_comments(const Post& post, toml::table& comments)
{
    const Comments& c = post.comments;
    toml::table substitute;
    for (const auto& [ch, text] : c.substitute)
        substitute.insert(std::string(1, ch), text);
    comments = toml::table{{"enabled", c.enabled},     {"prefix", c.prefix},
                           {"suffix", c.suffix},       {"forbidden", c.forbidden},
                           {"substitute", substitute}, {"max_length", c.max_length},
                           {"uppercase", c.uppercase}};
    const LineNumbers& n = post.line_numbers;
    return toml::table{{"enabled", n.enabled}, {"prefix", n.prefix},
                       {"start", n.start},     {"step", n.step},
                       {"max", n.max},         {"skip", string_array(n.skip)}};
}

} // namespace

std::string describe_post(const Post& post)
{
    std::vector<std::string> groups;
    if (post.modal_motion)
        groups.push_back("motion");
    if (post.modal_plane)
        groups.push_back("plane");
    const char* eol = post.end_of_line == "\r\n" ? "crlf" : post.end_of_line == "\r" ? "cr" : "lf";
    toml::table codes, comments, splines, blending, dwell;
    toml::table templates = text_tables(post, codes);
    toml::table arcs = motion_table(post, splines, blending, dwell);
    toml::table line_numbers = lines_and_comments(post, comments);
    toml::table root{
        {"name", post.name},
        {"description", post.description},
        {"extension", post.extension},
        {"end_of_line", eol},
        {"separator", post.separator},
        {"program_end", post.program_end},
        {"program_number", post.program_number},
        {"max_line_length", post.max_line_length},
        {"tool_changes", post.tool_changes},
        {"units", toml::table{{"output", post.units == OutputUnits::inch ? "inch" : "mm"},
                              {"mm_word", post.mm_word},
                              {"inch_word", post.inch_word}}},
        {"words", words_table(post)},
        {"modal", toml::table{{"groups", string_array(groups)}}},
        {"line_numbers", line_numbers},
        {"comments", comments},
        {"templates", templates},
        {"codes", codes},
        {"arcs", arcs},
        {"splines", splines},
        {"blending", blending},
        {"dwell", dwell},
        {"machine", toml::table{{"rapid_mm_min", post.machine.rapid_mm_min},
                                {"acceleration_mm_s2", post.machine.acceleration_mm_s2},
                                {"junction_deviation_mm", post.machine.junction_deviation_mm}}},
    };
    std::ostringstream out;
    out << "# post '" << post.name << "' resolved from " << post.source.string();
    for (const std::string& parent : post.inherits)
        out << " <- " << parent;
    out << "\n" << toml::toml_formatter(root) << "\n";
    return out.str();
}

} // namespace basso::gcode
