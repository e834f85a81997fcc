#include "html_report.hpp"

#include "report_assets.hpp"
#include "view_data.hpp"

#include "basso/core/error.hpp"
#include "basso/core/json.hpp"
#include "basso/core/output_file.hpp"

#include <algorithm>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>

namespace basso::cli {

namespace fs = std::filesystem;

namespace {

std::string num(double v)
{
    return json_number(v, 9);
}

/// The page's binary pieces: <script type="text/plain" id="bN"> elements,
/// referred to from the JSON by id.
class Blobs {
public:
    std::string add(const std::string& bytes)
    {
        const std::string id = "b" + std::to_string(m_count++);
        m_html += "<script type=\"text/plain\" id=\"" + id + "\">" + base64(bytes) + "</script>\n";
        return id;
    }
    const std::string& html() const noexcept { return m_html; }

private:
    std::string m_html;
    int m_count = 0;
};

std::string quantised_json(const Quantised& q, Blobs& blobs)
{
    return "\"lo\":" + num(q.lo) + ",\"step\":" + num(q.step) + ",\"data\":\"" +
           blobs.add(q.bytes) + "\"";
}

std::string surface_json(const PageSurface& s, std::size_t max_vertices, Blobs& blobs)
{
    if (!s.heights || s.heights->empty())
        throw InputError("report.html", "surface " + s.key + " has no heights");
    const HeightField& h = *s.heights;
    const Decimation d = decimate(h.rows(), h.cols(), max_vertices);
    const double p = h.pixel();
    std::ostringstream o;
    o << "{\"key\":" << json_string(s.key) << ",\"label\":" << json_string(s.label)
      << ",\"rows\":" << d.rows << ",\"cols\":" << d.cols << ",\"stride\":" << d.stride
      << ",\"source_rows\":" << h.rows() << ",\"source_cols\":" << h.cols()
      << ",\"pixel_mm\":" << num(p) << ",\"x0\":" << num(s.x0 + 0.5 * p)
      << ",\"y0\":" << num(s.y0 + (h.rows() - 0.5) * p) << ",\"dx\":" << num(d.stride * p)
      << ",\"base_z\":" << num(s.base_z) << ",\"heights\":{"
      << quantised_json(quantise(sample_vertices(h, d, s.masked)), blobs) << "}";
    if (s.deviation)
        o << ",\"deviation\":{\"full_left_mm\":" << num(s.full_left_mm)
          << ",\"full_gouge_mm\":" << num(s.full_gouge_mm) << ","
          << quantised_json(quantise(sample_vertices(*s.deviation, d, false)), blobs) << "}";
    o << "}";
    return o.str();
}

/// The finest vertex spacing of the surfaces (mm): the paths need no detail
/// finer than half of it.
double finest_spacing(const PageInput& in)
{
    double out = 1e300;
    for (const PageSurface& s : in.surfaces)
        out = std::min(out, decimate(s.heights->rows(), s.heights->cols(), in.max_vertices).stride *
                                s.heights->pixel());
    return out < 1e299 ? out : 0.1;
}

std::string paths_json(const PageInput& in, Blobs& blobs)
{
    double tolerance = std::max(0.002, 0.5 * finest_spacing(in));
    std::vector<PathLines> lines;
    for (int attempt = 0; attempt < 12; ++attempt, tolerance *= 2.0) {
        lines.clear();
        std::size_t points = 0;
        for (const PagePaths& p : in.paths) {
            lines.push_back(path_lines(*p.program, p.tool, tolerance));
            points += point_count(lines.back());
        }
        if (points <= in.max_path_points)
            break;
    }
    Box box;
    for (const PathLines& l : lines)
        box.add(l.feed), box.add(l.rapid);
    std::ostringstream o;
    o << "{\"tolerance_mm\":" << num(tolerance) << ",\"lo\":[" << num(box.lo.x) << ","
      << num(box.lo.y) << "," << num(box.lo.z) << "],\"hi\":[" << num(box.hi.x) << ","
      << num(box.hi.y) << "," << num(box.hi.z) << "],\"operations\":[";
    for (std::size_t k = 0; k < lines.size(); ++k)
        o << (k ? "," : "") << "{\"label\":" << json_string(in.paths[k].label)
          << ",\"points\":" << point_count(lines[k]) << ",\"feed\":\""
          << blobs.add(quantise_points(lines[k].feed, box)) << "\",\"rapid\":\""
          << blobs.add(quantise_points(lines[k].rapid, box)) << "\"}";
    o << "]}";
    return o.str();
}

/// `json` safe inside a <script> element: no "</" that could close it.
std::string script_safe(std::string json)
{
    for (std::size_t at = 0; (at = json.find("</", at)) != std::string::npos; at += 3)
        json.replace(at, 2, "<\\/");
    return json;
}

std::string html_escape(const std::string& text)
{
    std::string out;
    for (const char ch : text)
        out += ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : ch == '&' ? "&amp;" : std::string(1, ch);
    return out;
}

std::string previews_html(const PageInput& in)
{
    std::string out;
    for (const auto& [name, png] : in.previews)
        out += "<figure><img alt=\"" + html_escape(name) + "\" src=\"data:image/png;base64," +
               base64(png) + "\"><figcaption>" + html_escape(name) + "</figcaption></figure>\n";
    for (const std::string& name : in.skipped_previews)
        out += "<p>" + html_escape(name) + ": not embedded (too large), beside this page</p>\n";
    return out;
}

/// A mark of the page template and the pieces that replace it, in order.
struct Fill {
    std::string_view mark;
    std::initializer_list<std::string_view> pieces;
};

/// `page` with each mark (in the order they appear in it) replaced by its
/// pieces: the page is built once, without copying its big pieces twice.
std::string fill_template(std::string_view page, std::initializer_list<Fill> fills)
{
    std::size_t total = page.size();
    for (const Fill& f : fills)
        for (std::string_view piece : f.pieces)
            total += piece.size();
    std::string out;
    out.reserve(total);
    std::size_t from = 0;
    for (const Fill& f : fills) {
        const std::size_t at = page.find(f.mark, from);
        if (at == std::string_view::npos)
            throw InputError("report.html", "the page template lacks " + std::string(f.mark));
        out.append(page.substr(from, at - from));
        for (std::string_view piece : f.pieces)
            out.append(piece);
        from = at + f.mark.size();
    }
    return out.append(page.substr(from));
}

} // namespace

PageData page_data(const PageInput& in)
{
    Blobs blobs;
    std::ostringstream data;
    data << "\"surfaces\":[";
    std::vector<std::string> keys;
    for (std::size_t i = 0; i < in.surfaces.size(); ++i) {
        PageSurface s = in.surfaces[i];
        // Keys select a view (#view=KEY): several files may bring the same.
        const std::string key = s.key;
        for (int n = 2; std::find(keys.begin(), keys.end(), s.key) != keys.end(); ++n)
            s.key = key + "-" + std::to_string(n);
        keys.push_back(s.key);
        data << (i ? "," : "") << surface_json(s, in.max_vertices, blobs);
    }
    data << "],\"paths\":" << paths_json(in, blobs);
    return {data.str(), blobs.html()};
}

std::string html_page(const PageInput& in, const PageData& data)
{
    std::ostringstream all;
    all << "{\"title\":" << json_string(in.title) << ",\"kind\":" << json_string(in.kind)
        << ",\"tolerance_mm\":" << num(in.tolerance_mm)
        << ",\"report\":" << (in.report_json.empty() ? "null" : in.report_json) << "," << data.json
        << "}";
    const std::string json = script_safe(all.str());
    const std::string title = html_escape(in.title), previews = previews_html(in);
    const std::string_view open = "<script>\n", next = "\n</script>\n<script>\n",
                           close = "\n</script>\n";
    return fill_template(
        assets::report_page_html(),
        {{"<!--BASSO_TITLE-->", {title}},
         {"<!--BASSO_PREVIEWS-->", {previews}},
         {"<!--BASSO_SCRIPTS-->",
          {"<script type=\"application/json\" id=\"basso-data\">", json, "</script>\n", data.blobs,
           open, assets::three_js(), next, assets::orbit_controls_js(), next,
           assets::report_summary_js(), next, assets::report_page_js(), close}}});
}

std::string html_page(const PageInput& in)
{
    return html_page(in, page_data(in));
}

void write_html_page(const fs::path& path, const PageInput& input, const PageData& data)
{
    write_text_file(path, html_page(input, data));
}

void write_html_page(const fs::path& path, const PageInput& input)
{
    write_text_file(path, html_page(input));
}

void read_previews(PageInput& page, const fs::path& folder, const std::vector<std::string>& names,
                   std::size_t max_bytes)
{
    std::size_t total = 0;
    for (const std::string& name : names) {
        if (fs::path(name).extension() != ".png")
            continue;
        std::ifstream in(folder / name, std::ios::binary);
        if (!in)
            continue;
        std::ostringstream bytes;
        bytes << in.rdbuf();
        total += bytes.str().size();
        if (total > max_bytes)
            page.skipped_previews.push_back(fs::path(name).filename().string());
        else
            page.previews.emplace_back(fs::path(name).filename().string(), bytes.str());
    }
}

} // namespace basso::cli
