#include "basso/sim/report.hpp"

#include "basso/core/json.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace basso::sim {

namespace {

std::string number(double v)
{
    return json_number(v, 9);
}

std::string quoted(const std::string& s)
{
    return json_string(s);
}

void write_time(std::ostringstream& out, const SimResult& r, const SimOptions& o)
{
    const TimeEstimate& t = r.stats.time;
    out << "  \"time\": {\"feed_s\": " << number(t.feed_s) << ", \"rapid_s\": " << number(t.rapid_s)
        << ", \"dwell_s\": " << number(t.dwell_s) << ", \"total_s\": " << number(t.total_s)
        << ", \"accelerated_s\": " << number(t.accelerated_s)
        << ", \"rapid_rate_mm_min\": " << number(o.time.rapid_mm_min)
        << ", \"acceleration_mm_s2\": " << number(o.time.acceleration_mm_s2)
        << ", \"junction_deviation_mm\": " << number(o.time.junction_deviation_mm) << "},\n";
    out << "  \"length\": {\"feed_mm\": " << number(t.feed_mm)
        << ", \"rapid_mm\": " << number(t.rapid_mm) << "},\n";
}

void write_warnings(std::ostringstream& out, const SimResult& r)
{
    out << "  \"warning_counts\": {";
    for (int k = 0; k < 5; ++k)
        out << (k ? ", " : "") << quoted(warning_name(static_cast<WarningKind>(k))) << ": "
            << r.stats.warning_counts[k];
    out << "},\n  \"warnings\": [";
    for (std::size_t i = 0; i < r.warnings.size(); ++i) {
        const SimWarning& w = r.warnings[i];
        out << (i ? ",\n" : "\n") << "    {\"kind\": " << quoted(warning_name(w.kind))
            << ", \"line\": " << w.line << ", \"depth_mm\": " << number(w.depth)
            << ", \"message\": " << quoted(w.message) << "}";
    }
    out << (r.warnings.empty() ? "]" : "\n  ]");
}

void write_deviation(std::ostringstream& out, const Deviation& d, std::size_t max_lines)
{
    out << ",\n  \"deviation\": {\"tolerance_mm\": " << number(d.tolerance)
        << ", \"cells\": " << d.cells << ", \"max_gouge_mm\": " << number(d.max_gouge)
        << ", \"max_leftover_mm\": " << number(d.max_leftover)
        << ", \"mean_leftover_mm\": " << number(d.mean_leftover)
        << ", \"rms_mm\": " << number(d.rms) << ", \"gouged_cells\": " << d.gouged_cells
        << ", \"leftover_cells\": " << d.leftover_cells
        << ", \"gouging_line_count\": " << d.lines.size() << ",\n    \"gouging_lines\": [";
    for (std::size_t i = 0; i < d.lines.size() && i < max_lines; ++i)
        out << (i ? ", " : "") << "{\"line\": " << d.lines[i].line
            << ", \"depth_mm\": " << number(d.lines[i].depth) << ", \"cells\": " << d.lines[i].cells
            << "}";
    out << "]}";
}

} // namespace

std::string report_json(const ReportInput& in)
{
    const SimResult& r = *in.result;
    std::ostringstream out;
    out << "{\n  \"program\": " << quoted(in.program_name) << ",\n";
    out << "  \"tool\": " << quoted(in.cutter->spec()) << ",\n";
    out << "  \"stock\": {\"width_mm\": " << number(in.stock->width)
        << ", \"height_mm\": " << number(in.stock->height)
        << ", \"thickness_mm\": " << number(in.stock->thickness)
        << ", \"pixel_mm\": " << number(in.stock->pixel) << ", \"cols\": " << r.cut.cols()
        << ", \"rows\": " << r.cut.rows() << ", \"origin_mm\": ["
        << number(in.options->stock_origin.x) << ", " << number(in.options->stock_origin.y) << ", "
        << number(in.options->stock_origin.z) << "]},\n";
    if (!r.stats.tools.empty()) {
        out << "  \"tools\": [";
        for (std::size_t i = 0; i < r.stats.tools.size(); ++i) {
            const ToolStats& t = r.stats.tools[i];
            out << (i ? ",\n    " : "\n    ") << "{\"tool\": " << t.tool
                << ", \"cutter\": " << quoted(t.cutter) << ", \"motions\": " << t.motions
                << ", \"feed_mm\": " << number(t.feed_mm) << ", \"feed_s\": " << number(t.feed_s)
                << ", \"material_removed_mm3\": " << number(t.removed_mm3) << "}";
        }
        out << "],\n";
    }
    out << "  \"motions\": " << r.stats.motions << ",\n  \"segments\": " << r.stats.segments
        << ",\n";
    write_time(out, r, *in.options);
    out << "  \"material_removed_mm3\": " << number(r.stats.removed_mm3) << ",\n";
    out << "  \"lowest_z_mm\": " << number(r.stats.lowest_z) << ",\n";
    write_warnings(out, r);
    if (in.deviation)
        write_deviation(out, *in.deviation, in.max_gouge_lines);
    if (!in.extra_json.empty())
        out << ",\n  " << in.extra_json;
    out << "\n}\n";
    return out.str();
}

} // namespace basso::sim
