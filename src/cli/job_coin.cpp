#include "job_coin.hpp"

#include "common.hpp"

#include "basso/core/error.hpp"
#include "basso/io/preview.hpp"

#include <algorithm>

namespace basso::cli {

namespace fs = std::filesystem;

namespace {

design::LegendSpec read_legend(JobTable& t, const fs::path& folder)
{
    design::LegendSpec l;
    const auto text = t.text("text");
    if (!text)
        t.fail("", "key '" + t.full_key("text") + "' is missing");
    l.text = *text;
    if (const auto font = t.text("font")) {
        const fs::path p(*font);
        const bool file = font->find('/') != std::string::npos || p.has_extension();
        l.font = file && p.is_relative() && !folder.empty() ? (folder / p).string() : *font;
    }
    const std::string position = t.text("position").value_or("top");
    if (position != "top" && position != "bottom" && position != "straight")
        t.fail("position", "must be \"top\", \"bottom\" or \"straight\"");
    l.layout = position == "straight" ? design::LegendLayout::straight : design::LegendLayout::arc;
    const bool bottom = position == "bottom";
    l.direction =
        bottom ? design::TextDirection::counterclockwise : design::TextDirection::clockwise;
    if (const auto direction = t.text("direction")) {
        if (*direction != "cw" && *direction != "ccw")
            t.fail("direction", "must be \"cw\" or \"ccw\"");
        l.direction = *direction == "cw" ? design::TextDirection::clockwise
                                         : design::TextDirection::counterclockwise;
    }
    l.angle_deg = t.number("angle_deg").value_or(bottom ? 270.0 : 90.0);
    l.radius_mm = t.positive("radius_mm").value_or(0.0);
    if (l.layout == design::LegendLayout::arc && l.radius_mm <= 0)
        t.fail("", "key '" + t.full_key("radius_mm") + "' (the baseline's radius) is missing");
    l.max_arc_deg = t.positive("max_arc_deg").value_or(360.0);
    l.x_mm = t.number("x_mm").value_or(0.0);
    l.y_mm = t.number("y_mm").value_or(0.0);
    l.rotation_deg = t.number("rotation_deg").value_or(0.0);
    l.cap_height_mm = t.positive("cap_height_mm").value_or(l.cap_height_mm);
    l.letter_height_mm = t.positive("letter_height_mm").value_or(l.letter_height_mm);
    l.draft_deg = t.positive("draft_deg", true).value_or(l.draft_deg);
    l.letter_spacing_mm = t.number("letter_spacing_mm").value_or(0.0);
    l.incuse = t.boolean("incuse").value_or(false);
    return l;
}

/// Lays the legend out now: its font, its text and its arc are checked.
void check_legend(JobTable& t, const design::LegendSpec& l, double tolerance)
{
    std::optional<design::Font> font;
    try {
        font.emplace(l.font, "font");
    } catch (const InputError& e) {
        t.fail(t.text("font") ? "font" : "", e.problem());
    }
    try {
        design::lay_out_legend(l, *font, tolerance, "legend");
    } catch (const InputError& e) {
        t.fail(e.location() == "text" ? "text" : std::string(e.location()), e.problem());
    }
}

template <typename Read> void sub_table(JobTable& t, const char* key, Read read)
{
    if (const toml::table* table = t.table(key)) {
        JobTable sub(*table, t.file(), t.full_key(key));
        read(sub);
        sub.check_unknown();
    }
}

} // namespace

design::CoinSpec read_coin(JobTable& t, const fs::path& folder)
{
    design::CoinSpec s;
    s.diameter_mm = t.positive("diameter_mm").value_or(s.diameter_mm);
    s.pixel_mm = t.positive("pixel_mm").value_or(s.pixel_mm);
    s.field_mm = t.number("field_mm").value_or(0.0);
    sub_table(t, "rim", [&](JobTable& r) {
        s.rim.width_mm = r.positive("width_mm", true).value_or(s.rim.width_mm);
        s.rim.height_mm = r.positive("height_mm", true).value_or(s.rim.height_mm);
        s.rim.draft_deg = r.positive("draft_deg", true).value_or(s.rim.draft_deg);
    });
    sub_table(t, "beads", [&](JobTable& b) {
        s.beads.diameter_mm = b.positive("diameter_mm").value_or(0.0);
        s.beads.count = b.integer("count", 1, 100000).value_or(0);
        s.beads.spacing_mm = b.positive("spacing_mm").value_or(0.0);
        s.beads.height_mm = b.positive("height_mm").value_or(s.beads.height_mm);
        s.beads.radius_mm = b.positive("radius_mm").value_or(0.0);
        if (s.beads.count > 0 && s.beads.spacing_mm > 0)
            b.fail("spacing_mm", "give either count or spacing_mm, not both");
    });
    s.portrait.diameter_mm = 0.6 * s.diameter_mm;
    sub_table(t, "portrait", [&](JobTable& p) {
        s.portrait.diameter_mm = p.positive("diameter_mm", true).value_or(s.portrait.diameter_mm);
        s.portrait.depth_mm = p.positive("depth_mm").value_or(s.portrait.depth_mm);
    });
    try {
        design::check_coin_spec(s, t.file());
    } catch (const InputError& e) {
        throw InputError(t.file(), "", "key '" + e.location() + "': " + e.problem());
    }
    const double tolerance = 0.1 * s.pixel_mm;
    if (const toml::array* legends = t.table_array("legend"))
        for (std::size_t k = 0; k < legends->size(); ++k) {
            JobTable l(*legends->get(k)->as_table(), t.file(),
                       t.full_key("legend[" + std::to_string(k + 1) + "]"));
            s.legends.push_back(read_legend(l, folder));
            l.check_unknown();
            check_legend(l, s.legends.back(), tolerance);
        }
    return s;
}

design::CoinFace compose_job_coin(const design::CoinSpec& spec, const HeightField& portrait,
                                  const fs::path& job_file)
{
    try {
        return design::compose_coin(spec, portrait, job_file.string());
    } catch (const InputError& e) {
        throw InputError(job_file.string(), "", "key '" + e.location() + "': " + e.problem());
    }
}

HeightField struck_coin(const HeightField& cut)
{
    HeightField coin = cut;
    const int cols = cut.cols();
    for (int r = 0; r < cut.rows(); ++r)
        for (int c = 0; c < cols; ++c) {
            coin.at(r, c) = -cut.at(r, cols - 1 - c);
            coin.set_foreground(r, c, cut.foreground(r, cols - 1 - c));
        }
    return coin;
}

void write_coin_png(const fs::path& path, const HeightField& cut, const HeightField& face)
{
    io::write_image_png(path, io::render_shaded(struck_coin(cut), relief_preview_options(face)));
}

} // namespace basso::cli
