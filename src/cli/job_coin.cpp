#include "job_coin.hpp"

#include "common.hpp"

#include "basso/core/error.hpp"
#include "basso/core/json.hpp"
#include "basso/io/preview.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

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

namespace {

const char* const element_names[] = {"rim", "beads", "portrait", "lettering"};

const std::vector<std::uint8_t>& element_mask(const design::CoinFace& face, const std::string& name)
{
    return name == "rim"        ? face.masks.rim
           : name == "beads"    ? face.masks.beads
           : name == "portrait" ? face.masks.portrait
                                : face.masks.lettering;
}

/// The face cell under machine XY (x, y) of `grid`, or -1 off the face.
long face_cell(const HeightField& face, const HeightField& grid, double x, double y, bool die)
{
    double fx = x - 0.5 * (grid.width_mm() - face.width_mm());
    const double fy = y - 0.5 * (grid.height_mm() - face.height_mm());
    if (die)
        fx = face.width_mm() - fx;
    const int c = static_cast<int>(std::floor(fx / face.pixel()));
    const int r = face.rows() - 1 - static_cast<int>(std::floor(fy / face.pixel()));
    if (r < 0 || c < 0 || r >= face.rows() || c >= face.cols())
        return -1;
    return static_cast<long>(face.index(r, c));
}

} // namespace

std::vector<std::string> read_coin_elements(JobTable& t, bool job_has_coin)
{
    const auto text = t.text("elements");
    if (!text)
        return {};
    if (!job_has_coin)
        t.fail("elements", "needs a [coin] section (the elements are a coin face's)");
    std::vector<std::string> out;
    std::stringstream list(*text);
    for (std::string name; std::getline(list, name, ',');) {
        name.erase(0, name.find_first_not_of(' '));
        name.erase(name.find_last_not_of(' ') + 1);
        if (std::find(std::begin(element_names), std::end(element_names), name) ==
            std::end(element_names))
            t.fail("elements", "'" + name + "' is not rim, beads, portrait or lettering");
        out.push_back(name);
    }
    if (out.empty())
        t.fail("elements", "is empty");
    return out;
}

std::shared_ptr<const toolpath::RestRegion> coin_region(const design::CoinFace& face,
                                                        const std::vector<std::string>& elements,
                                                        const tool::Cutter& cutter,
                                                        const HeightField& relief_z, bool die)
{
    const HeightField& f = face.heights;
    std::vector<unsigned char> in_face(f.size(), 0);
    float lo = 1e30f, hi = -1e30f;
    for (const std::string& name : elements) {
        const auto& mask = element_mask(face, name);
        for (std::size_t i = 0; i < mask.size(); ++i)
            if (mask[i]) {
                in_face[i] = 1;
                lo = std::min(lo, f.heights()[i]), hi = std::max(hi, f.heights()[i]);
            }
    }
    std::vector<unsigned char> cells(relief_z.size(), 0);
    for (int r = 0; r < relief_z.rows(); ++r)
        for (int c = 0; c < relief_z.cols(); ++c) {
            const long k = face_cell(f, relief_z, relief_z.x_of(c), relief_z.y_of(r), die);
            cells[relief_z.index(r, c)] = k >= 0 && in_face[static_cast<std::size_t>(k)] ? 1 : 0;
        }
    const double height = hi > lo ? static_cast<double>(hi - lo) : 0.0;
    const double grow = std::min(cutter.radius(), cutter.radius_at(height)) + relief_z.pixel();
    return std::make_shared<const toolpath::RestRegion>(
        toolpath::RestRegion(relief_z.rows(), relief_z.cols(), relief_z.pixel(), std::move(cells))
            .grown(grow));
}

std::vector<CoinElementCut> coin_element_cuts(const design::CoinFace& face,
                                              const HeightField& leftover,
                                              const HeightField& relief_z, bool die,
                                              double tolerance_mm)
{
    std::vector<CoinElementCut> out;
    for (const char* name : element_names) {
        const auto& mask = element_mask(face, name);
        CoinElementCut cut{name, 0, 0.0};
        std::size_t good = 0;
        for (int r = 0; r < leftover.rows(); ++r)
            for (int c = 0; c < leftover.cols(); ++c) {
                const long k =
                    face_cell(face.heights, relief_z, leftover.x_of(c), leftover.y_of(r), die);
                if (k < 0 || !mask[static_cast<std::size_t>(k)])
                    continue;
                ++cut.cells;
                good += leftover.at(r, c) <= tolerance_mm ? 1 : 0;
            }
        if (cut.cells == 0)
            continue;
        cut.cut_fraction = static_cast<double>(good) / static_cast<double>(cut.cells);
        out.push_back(cut);
    }
    return out;
}

std::string coin_report_json(const std::vector<CoinElementCut>& cuts)
{
    std::string elements, warnings;
    for (const CoinElementCut& c : cuts) {
        elements += (elements.empty() ? "" : ",") + json_string(c.name) +
                    ":{\"cells\":" + std::to_string(c.cells) +
                    ",\"cut_fraction\":" + json_number(c.cut_fraction, 4) + "}";
        if (c.cut_fraction < 0.9)
            warnings +=
                std::string(warnings.empty() ? "" : ",") +
                json_string(c.name + ": the tools cut only " +
                            std::to_string(static_cast<int>(std::lround(100 * c.cut_fraction))) +
                            " % of it within the tolerance (a finer tool would cut more)");
    }
    return "{\"elements\":{" + elements + "},\"warnings\":[" + warnings + "]}";
}

std::string coin_summary_text(const std::vector<CoinElementCut>& cuts)
{
    std::string out;
    for (const CoinElementCut& c : cuts) {
        char line[200];
        std::snprintf(line, sizeof line,
                      "  coin %-9s %8zu cells, %5.1f %% cut within the tolerance%s\n",
                      c.name.c_str(), c.cells, 100.0 * c.cut_fraction,
                      c.cut_fraction < 0.9 ? "  (warning: a finer tool would cut more)" : "");
        out += line;
    }
    return out;
}

void write_coin_png(const fs::path& path, const HeightField& cut, const HeightField& face)
{
    io::write_image_png(path, io::render_shaded(struck_coin(cut), relief_preview_options(face)));
}

} // namespace basso::cli
