// basso simulate: run any G-code program on a stock z-map (ARCHITECTURE.md).
#include "app.hpp"
#include "common.hpp"
#include "html_report.hpp"
#include "simulation_html.hpp"

#include "basso/core/error.hpp"
#include "basso/core/output_file.hpp"
#include "basso/core/units.hpp"
#include "basso/gcode/interp.hpp"
#include "basso/io/exr.hpp"
#include "basso/io/png.hpp"
#include "basso/io/preview.hpp"
#include "basso/relief/detail.hpp"
#include "basso/sim/deviation.hpp"
#include "basso/sim/report.hpp"
#include "basso/sim/simulate.hpp"
#include "basso/tool/cutter.hpp"
#include "basso/tool/tool_library.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <utility>

namespace basso::cli {

namespace fs = std::filesystem;

namespace {

struct SimulateOptions {
    std::string program;
    std::string tool;
    std::string stock;
    std::optional<double> pixel;
    std::string output;
    std::string target;
    std::optional<double> depth;
    std::string png;
    std::string report;
    std::string html;
    std::string heatmap;
    std::string gouge_map;
    std::string leftover_map;
    double tolerance = 0.01;
    sim::TimeOptions time;
    gcode::InterpOptions interp;
    std::string subroutine_path;
    bool canon = false;
    std::string tool_table;
    std::string offsets;
    std::string machine_units = "mm";
    std::optional<double> stock_top;
    std::vector<double> stock_origin;
    std::map<int, tool::Cutter> library_cutters; // --tool-table TOOLS.toml: by T number
};

void add_options(CLI::App& app, SimulateOptions& o)
{
    app.add_option("PROGRAM", o.program, "G-code program (LinuxCNC, GRBL, Mach3, Fanuc style)")
        ->required();
    app.add_option("--tool", o.tool,
                   "cutter SPEC: flat:D ball:D bull:D:r vbit:D:ANGLE taper:... "
                   "(required without --tool-table, and then G41/G42 compensate by its diameter; "
                   "with a table, the cutter of tools it lacks)");
    app.add_option("--tool-table", o.tool_table,
                   "LinuxCNC tool table (.tbl): each T..M6 / M61 switches to that tool's cutter "
                   "(the comment's SPEC, e.g. ';ball:3.175', or 'ball', else a flat end mill "
                   "of diameter D); Z is the length G43 applies, D the diameter G41/G42 use; "
                   "or basso's tool library (.toml) whose [[tool]]s have a 'number' (and "
                   "'length')");
    app.add_option("--offsets", o.offsets,
                   "LinuxCNC parameter file (.var) with the controller's offsets (G54-G59.3, "
                   "G28/G30 positions, G92): G53/G28/G30 then move exactly");
    app.add_option("--machine-units", o.machine_units,
                   "units of --tool-table and --offsets: mm (default) or inch")
        ->check(CLI::IsMember({"mm", "inch"}));
    app.add_option("--stock", o.stock,
                   "stock WxHxT in mm, its lower-left top corner at --stock-origin (default X0 "
                   "Y0 Z0); or 'auto': the cutting moves' XY extent plus the tool radius, from "
                   "the highest cut (or --stock-top) down to 1 mm below the lowest (required)");
    app.add_option("--stock-origin", o.stock_origin,
                   "X Y Z (mm, program coordinates) of the stock's lower-left top corner")
        ->expected(3);
    app.add_option("--stock-top", o.stock_top, "with --stock auto: Z of the stock's top (mm)");
    app.add_option("--pixel", o.pixel, "z-map cell size in mm (default: the target's, else 0.1)");
    app.add_option("-o,--output", o.output, "cut surface (.exr, heights in mm) (required)");
    app.add_option("--subroutine-path", o.subroutine_path,
                   "folders (DIR[:DIR]) searched for NAME.ngc subroutine files after the "
                   "program's own");
    app.add_option("--max-blocks", o.interp.max_blocks,
                   "stop a program after this many blocks, as an endless loop (default 10000000)")
        ->check(CLI::PositiveNumber);
    // For the differential tests against LinuxCNC's rs274 -g: the canonical
    // motion, one call a line, and nothing simulated.
    app.add_flag("--canon", o.canon, "print the canonical motion and stop")->group("");
    app.add_option("--target", o.target, "relief the program should cut (.exr)");
    app.add_option("--depth", o.depth, "relief depth in mm, placed as basso mill places it");
    app.add_option("--png", o.png, "shaded preview of the cut (.png)");
    app.add_option("--report", o.report, "report (.json): times, lengths, material, warnings");
    app.add_option("--html", o.html,
                   "self-contained page (.html): the cut in 3D (and the target and deviation), "
                   "the toolpath per tool, the report");
    app.add_option("--heatmap", o.heatmap,
                   "with --target: deviation heat map, blue left, red gouged");
    app.add_option("--gouge-map", o.gouge_map, "with --target: gouge depth per cell (.exr, mm)");
    app.add_option("--leftover-map", o.leftover_map, "with --target: material left (.exr, mm)");
    app.add_option("--tolerance", o.tolerance,
                   "with --target: deviation counted beyond this (mm, default 0.01)");
    app.add_option("--accel", o.time.acceleration_mm_s2,
                   "acceleration for the time estimate, mm/s^2 (default 500, as the shipped posts' "
                   "[machine])");
    app.add_option("--rapid", o.time.rapid_mm_min,
                   "rapid rate for the time estimates, mm/min (default 5000)");
    app.add_option("--junction-deviation", o.time.junction_deviation_mm,
                   "cornering for the time estimate, mm (GRBL's $11, default 0.01)");
}

void check_options(const SimulateOptions& o)
{
    for (const auto& [value, name] :
         {std::pair{&o.stock, "--stock"}, std::pair{&o.output, "--output"}})
        if (value->empty())
            throw InputError(name, "is required");
    if (o.tool.empty() && o.tool_table.empty())
        throw InputError("--tool", "is required (or --tool-table FILE)");
    if (o.stock_top && o.stock != "auto")
        throw InputError("--stock-top", "only means something with --stock auto");
    if (!o.stock_origin.empty() && o.stock == "auto")
        throw InputError("--stock-origin", "--stock auto places the stock itself");
    check_output(o.output, {".exr"});
    for (const std::string* png : {&o.png, &o.heatmap})
        if (!png->empty())
            check_output(*png, {".png"});
    for (const std::string* exr : {&o.gouge_map, &o.leftover_map})
        if (!exr->empty())
            check_output(*exr, {".exr"});
    if (!o.report.empty())
        check_output(o.report, {".json"});
    if (!o.html.empty())
        check_output(o.html, {".html"});
    const bool needs_target = !o.heatmap.empty() || !o.gouge_map.empty() || !o.leftover_map.empty();
    if (needs_target && o.target.empty())
        throw InputError("--heatmap", "deviation maps need --target RELIEF.exr");
    if (!o.target.empty() && !o.depth)
        throw InputError("--target", "needs --depth MM (the relief's depth as milled)");
    if (o.depth && o.target.empty())
        throw InputError("--depth", "only means something with --target");
    if (!(o.tolerance >= 0.0))
        throw InputError("--tolerance", "must be 0 mm or more");
    require_positive(o.time.acceleration_mm_s2, "--accel");
    require_positive(o.time.rapid_mm_min, "--rapid");
    require_positive(o.time.junction_deviation_mm, "--junction-deviation");
}

std::string read_program(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path, "cannot open the program");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad())
        throw InputError(path, "cannot read the program");
    return text.str();
}

/// The cut on the target's grid (target + leftover - gouge) against the
/// target as the source: how much of the target's fine detail it keeps.
/// `silhouette`: the target relief's foreground mask.
relief::DetailMeasure cut_detail(const HeightField& target,
                                 const std::vector<std::uint8_t>& silhouette,
                                 const sim::Deviation& d)
{
    HeightField source = target, cut = target;
    source.mask() = silhouette;
    for (std::size_t i = 0; i < cut.size(); ++i)
        cut.heights()[i] += d.leftover.heights()[i] - d.gouge.heights()[i];
    return relief::measure_detail(cut, source);
}

std::string detail_json(const relief::DetailMeasure& m)
{
    if (!m.valid())
        return "\"detail\": null";
    return "\"detail\": {\"shade_gain\": " + number_text(m.shade_gain) +
           ", \"shade_fidelity\": " + number_text(m.shade_fidelity) +
           ", \"cells\": " + std::to_string(m.cells) + "}";
}

void print_summary(const sim::SimResult& r, const sim::StockSpec& stock, const Vec3& origin,
                   const sim::Deviation* d, const relief::DetailMeasure& detail, bool quiet)
{
    const sim::TimeEstimate& t = r.stats.time;
    std::printf("stock %s x %s x %s mm, its lower-left top corner at X%s Y%s Z%s\n",
                number_text(stock.width).c_str(), number_text(stock.height).c_str(),
                number_text(stock.thickness).c_str(), number_text(origin.x).c_str(),
                number_text(origin.y).c_str(), number_text(origin.z).c_str());
    std::printf("simulated %zu motions (%zu segments) on %d x %d cells\n", r.stats.motions,
                r.stats.segments, r.cut.cols(), r.cut.rows());
    std::printf("time: %s at feed rate (feed %s, rapid %s), %s with acceleration\n",
                format_seconds(t.total_s).c_str(), format_seconds(t.feed_s).c_str(),
                format_seconds(t.rapid_s).c_str(), format_seconds(t.accelerated_s).c_str());
    std::printf("removed %.1f mm^3, lowest Z %.4f mm\n", r.stats.removed_mm3, r.stats.lowest_z);
    for (const sim::ToolStats& tool : r.stats.tools)
        std::printf("  T%d %s: %zu motions, %.1f mm at feed (%s), removed %.1f mm^3\n", tool.tool,
                    tool.cutter.c_str(), tool.motions, tool.feed_mm,
                    format_seconds(tool.feed_s).c_str(), tool.removed_mm3);
    if (d)
        std::printf("deviation: max gouge %.4f mm (%zu cells, %zu lines), max leftover %.4f mm\n",
                    d->max_gouge, d->gouged_cells, d->lines.size(), d->max_leftover);
    if (detail.valid())
        std::printf("detail: the cut's shade gain is %.2f of the target's, fidelity %.2f\n",
                    detail.shade_gain, detail.shade_fidelity);
    if (quiet)
        return;
    for (std::size_t i = 0; i < r.warnings.size() && i < 10; ++i)
        std::fprintf(stderr, "basso: warning: %s\n", r.warnings[i].message.c_str());
    if (r.warnings.size() > 10)
        std::fprintf(stderr, "basso: warning: ... %zu more (see --report)\n",
                     r.warnings.size() - 10);
}

/// --tool-table TOOLS.toml: basso's tool library as a tool table, the tools
/// that have a `number` (sizes in mm whatever --machine-units says).
void read_library_table(SimulateOptions& o)
{
    const tool::ToolLibrary library = tool::load_tool_library(o.tool_table);
    for (const tool::ToolEntry& e : library.entries()) {
        if (e.number == 0)
            continue;
        if (o.library_cutters.count(e.number))
            throw InputError(o.tool_table, "tool number " + std::to_string(e.number) +
                                               " is given twice ('" + e.name + "')");
        gcode::ToolTableEntry t;
        t.number = t.pocket = e.number;
        t.length_mm = e.length;
        t.diameter_mm = e.cutter.diameter();
        t.comment = e.name;
        o.interp.tools.push_back(t);
        o.library_cutters.emplace(e.number, e.cutter);
    }
    if (o.interp.tools.empty())
        throw InputError(o.tool_table, "no [[tool]] has a 'number' (its T number in programs)");
}

/// The controller's files (--tool-table, --offsets) into the interpreter's options.
void read_controller_files(SimulateOptions& o)
{
    o.interp.machine_unit_mm = o.machine_units == "inch" ? 25.4 : 1.0;
    if (o.tool_table.size() > 5 && o.tool_table.substr(o.tool_table.size() - 5) == ".toml")
        read_library_table(o);
    else if (!o.tool_table.empty())
        o.interp.tools = gcode::read_tool_table(read_program(o.tool_table), o.tool_table,
                                                o.interp.machine_unit_mm);
    if (!o.offsets.empty())
        o.interp.parameters = gcode::read_parameter_file(read_program(o.offsets), o.offsets);
    // Without a table, G41/G42 compensate by the one cutter's diameter.
    if (o.interp.tools.empty() && !o.tool.empty())
        o.interp.comp_diameter_mm = tool::parse_cutter_spec(o.tool, "--tool").diameter();
    // Without the controller's offsets, machine coordinates are unknown.
    o.interp.exact_machine_moves = !o.offsets.empty();
}

gcode::Program read_and_interpret(SimulateOptions o)
{
    read_controller_files(o);
    for (std::size_t start = 0; start < o.subroutine_path.size();) {
        const std::size_t colon =
            std::min(o.subroutine_path.find(':', start), o.subroutine_path.size());
        if (colon > start)
            o.interp.subroutine_path.push_back(o.subroutine_path.substr(start, colon - start));
        start = colon + 1;
    }
    return gcode::interpret(read_program(o.program), o.program, o.interp);
}

/// The cutter of a tool table entry: a SPEC as the comment's first word
/// (";ball:3.175 finishing"), or 'ball'/'flat' and the D diameter, or a flat
/// end mill of diameter D; none without D.
std::optional<tool::Cutter> table_cutter(const gcode::ToolTableEntry& t, const std::string& table)
{
    const std::string where = table + ":line " + std::to_string(t.line);
    const std::string word = t.comment.substr(0, t.comment.find_first_of(" \t"));
    if (word.find(':') != std::string::npos)
        return tool::parse_cutter_spec(word, where);
    if (!(t.diameter_mm > 0.0))
        return std::nullopt;
    char spec[64];
    std::snprintf(spec, sizeof spec, "%s:%.6g", word == "ball" ? "ball" : "flat", t.diameter_mm);
    return tool::parse_cutter_spec(spec, where);
}

bool cutting(const gcode::Motion& m)
{
    return m.kind != gcode::MotionKind::rapid && m.kind != gcode::MotionKind::dwell;
}

/// The cutter of every tool the program's motions use, from the tool table
/// (`fallback`, --tool, for tools it lacks). A tool that cuts and has no
/// shape is an error naming the line that put it in the spindle.
std::map<int, tool::Cutter> program_cutters(const gcode::Program& program, const SimulateOptions& o,
                                            const std::vector<gcode::ToolTableEntry>& table,
                                            const tool::Cutter* fallback)
{
    std::map<int, tool::Cutter> out;
    std::map<int, bool> missing; // tools without a shape: do they cut?
    for (const gcode::Motion& m : program.motions) {
        if (m.kind == gcode::MotionKind::dwell || out.count(m.tool))
            continue;
        if (missing.count(m.tool) && (missing[m.tool] || !cutting(m)))
            continue;
        std::optional<tool::Cutter> c;
        for (const gcode::ToolTableEntry& t : table)
            if (t.number == m.tool)
                c = o.library_cutters.count(t.number) ? o.library_cutters.at(t.number)
                                                      : table_cutter(t, o.tool_table);
        if (!c && fallback)
            c = *fallback;
        if (c) {
            out.emplace(m.tool, *c);
            continue;
        }
        missing[m.tool] = cutting(m);
        if (!cutting(m))
            continue;
        int line = m.line;
        for (const gcode::ToolSwitch& s : program.tool_switches)
            if (s.tool == m.tool && s.line <= m.line)
                line = s.line;
        throw InputError(
            o.program, "line " + std::to_string(line),
            "tool T" + std::to_string(m.tool) + " has no shape: " +
                (m.tool == 0 ? "no tool is in the spindle (T0) and it cuts"
                             : "it is not in " + o.tool_table + " or has no diameter D there") +
                " (give its SPEC in the table's comment, or --tool)");
    }
    // Rapids of a tool with no shape (e.g. T0 before the first M6) sweep
    // with the first cutter the program uses.
    if (!out.empty())
        for (const auto& [tool, cuts] : missing)
            out.emplace(tool, out.begin()->second);
    return out;
}

/// --stock auto: the cutting moves' XY extent plus the largest tool radius,
/// from the highest cut that moves in XY (or --stock-top) to 1 mm below the
/// lowest cut.
sim::StockSpec auto_stock(const gcode::Program& program, const SimulateOptions& o,
                          const std::map<int, tool::Cutter>& cutters, const tool::Cutter* cutter,
                          Vec3& origin)
{
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    double top = -1e300, low = 1e300, radius = 0.0;
    for (const gcode::Motion& m : program.motions) {
        if (!cutting(m))
            continue;
        const auto it = cutters.find(m.tool);
        const tool::Cutter* c = it != cutters.end() ? &it->second : cutter;
        if (c)
            radius = std::max(radius, c->radius());
        const bool planar =
            m.kind == gcode::MotionKind::arc || m.start.x != m.end.x || m.start.y != m.end.y;
        std::vector<Vec3> points = gcode::linearize(m, 0.01, 4096);
        points.push_back(m.start);
        for (const Vec3& p : points) {
            const double z = p.z - m.tool_length;
            x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
            y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
            low = std::min(low, z);
            if (planar)
                top = std::max(top, z);
        }
    }
    if (low > 1e299)
        throw InputError("--stock", "auto: the program has no cutting moves (G1 G2 G3 G5)");
    if (o.stock_top)
        top = *o.stock_top;
    else if (top < -1e299)
        top = low; // only plunges
    if (!(top > low - 1.0 + 1e-9) && o.stock_top)
        throw InputError("--stock-top",
                         "is below the lowest cut less 1 mm (" + number_text(low) + " mm)");
    sim::StockSpec stock;
    stock.width = x1 - x0 + 2.0 * radius;
    stock.height = y1 - y0 + 2.0 * radius;
    stock.thickness = top - low + 1.0;
    origin = {x0 - radius, y0 - radius, top};
    if (!(stock.width > 0.0) || !(stock.height > 0.0))
        throw InputError("--stock", "auto: the cutting moves have no XY extent and no tool radius");
    return stock;
}

/// What simulating the options gives, before any file is written.
struct Simulated {
    gcode::Program program;
    std::optional<tool::Cutter> cutter;
    sim::StockSpec stock;
    Vec3 origin;
    sim::SimOptions options;
    std::optional<HeightField> target;
    std::vector<std::uint8_t> silhouette;
    sim::SimResult result;
    std::unique_ptr<sim::Deviation> deviation;
    relief::DetailMeasure detail;
};

std::unique_ptr<Simulated> simulate_options(const SimulateOptions& o, const GlobalOptions& global)
{
    const std::optional<tool::Cutter> given =
        o.tool.empty() ? std::nullopt
                       : std::optional<tool::Cutter>(tool::parse_cutter_spec(o.tool, "--tool"));
    SimulateOptions with_files = o;
    read_controller_files(with_files);
    auto s = std::make_unique<Simulated>();
    s->program = read_and_interpret(o);
    const gcode::Program& program = s->program;
    const std::map<int, tool::Cutter> cutters =
        o.tool_table.empty() ? std::map<int, tool::Cutter>{}
                             : program_cutters(program, with_files, with_files.interp.tools,
                                               given ? &*given : nullptr);
    if (!given && cutters.empty())
        throw InputError(o.program, "moves no tool that " + o.tool_table +
                                        " gives a shape (give --tool SPEC)");
    s->cutter = given ? *given : cutters.begin()->second;
    const tool::Cutter& cutter = *s->cutter;
    Vec3& origin = s->origin;
    sim::StockSpec& stock = s->stock;
    stock = o.stock == "auto" ? auto_stock(program, o, cutters, &cutter, origin)
                              : sim::parse_stock_size(o.stock, "--stock");
    if (o.stock_origin.size() == 3)
        origin = {o.stock_origin[0], o.stock_origin[1], o.stock_origin[2]};
    std::optional<HeightField>& target = s->target;
    std::vector<std::uint8_t>& silhouette = s->silhouette; // the target's foreground
    if (!o.target.empty()) {
        const HeightField relief = io::read_exr(o.target);
        silhouette = relief.mask();
        target = naming_settings({{"depth", "--depth"}, {"target", "--target"}},
                                 [&] { return sim::place_target(relief, *o.depth); });
        if (!relief.pixel_known() && !o.pixel)
            throw InputError(o.target, "has no pixel size: give --pixel MM");
        if (!relief.pixel_known())
            target->set_pixel(*o.pixel);
    }
    stock.pixel = o.pixel ? *o.pixel : target ? target->pixel() : 0.1;
    sim::check_stock(stock, "--pixel");
    require_memory({global.max_memory_gb, global.quiet},
                   sim::estimated_simulation_bytes(stock, target ? double(target->size()) : 0.0),
                   "--pixel",
                   "a stock of " + number_text(stock.pixel) + " mm cells (" +
                       std::to_string(stock.cols()) + " x " + std::to_string(stock.rows()) + ")",
                   [&](double share) {
                       return "cells of " + coarser_pixel(stock.pixel, share) + " mm or larger fit";
                   });

    sim::SimOptions& options = s->options;
    options.time = o.time;
    options.tools = cutters;
    options.stock_origin = origin;
    s->result = naming_settings({{"stock", "--stock"}}, [&] {
        return sim::simulate(program, cutter, stock, options, console_progress(global.quiet));
    });
    if (target)
        s->deviation = std::make_unique<sim::Deviation>(
            sim::compare_with_target(s->result, program, *target, o.tolerance));
    if (s->deviation)
        s->detail = cut_detail(*target, silhouette, *s->deviation);
    return s;
}

std::string simulation_report(const SimulateOptions& o, const Simulated& s)
{
    sim::ReportInput input{
        o.program,  &s.result,         &*s.cutter, &s.stock,
        &s.options, s.deviation.get(), 200,        s.deviation ? detail_json(s.detail) : ""};
    return sim::report_json(input);
}

/// The simulation's surfaces and paths added to `page`, which keeps `s` alive.
void add_to_page(const SimulateOptions& o, std::shared_ptr<const Simulated> s, PageInput& page,
                 const std::string& prefix)
{
    add_simulation({prefix, &s->program, &s->result, &s->stock, s->origin,
                    s->target ? &*s->target : nullptr, s->deviation.get()},
                   page);
    page.tolerance_mm = o.tolerance;
    page.keep.push_back(std::move(s));
}

int run_simulate(const SimulateOptions& o, const GlobalOptions& global)
{
    if (o.canon) {
        const std::string text = gcode::canonical_text(read_and_interpret(o));
        std::fwrite(text.data(), 1, text.size(), stdout);
        return 0;
    }
    check_options(o);
    const std::shared_ptr<const Simulated> s = simulate_options(o, global);
    const sim::SimResult& result = s->result;
    const sim::Deviation* deviation = s->deviation.get();
    io::write_exr(o.output, result.cut);
    if (!o.png.empty()) {
        io::PreviewOptions look;
        look.vertical_exaggeration = 1.0;
        io::write_image_png(o.png, io::render_shaded(result.cut, look));
    }
    if (deviation) {
        if (!o.heatmap.empty())
            io::write_rgb_png(o.heatmap, deviation->gouge.cols(), deviation->gouge.rows(),
                              sim::heat_map_rgb(*deviation));
        if (!o.gouge_map.empty())
            io::write_exr(o.gouge_map, deviation->gouge);
        if (!o.leftover_map.empty())
            io::write_exr(o.leftover_map, deviation->leftover);
    }
    if (!o.report.empty())
        write_text_file(o.report, simulation_report(o, *s));
    if (!o.html.empty()) {
        PageInput page;
        page.title = fs::path(o.program).filename().string();
        page.kind = "simulation";
        page.report_json = simulation_report(o, *s);
        add_to_page(o, s, page, "");
        read_previews(page, "", {o.png, o.heatmap});
        write_html_page(o.html, page);
    }
    print_summary(result, s->stock, s->origin, deviation, s->detail, global.quiet);
    return 0;
}

} // namespace

void add_program_view(const ProgramView& view, const GlobalOptions& global, PageInput& page)
{
    SimulateOptions o;
    o.program = view.program;
    o.tool = view.tool;
    o.tool_table = view.tool_table;
    o.stock = view.stock;
    o.pixel = view.pixel;
    if (o.tool.empty() && o.tool_table.empty())
        throw InputError("--tool", "is required to view a program (or --tool-table FILE)");
    add_to_page(o, simulate_options(o, global), page, view.prefix);
}

Command add_simulate_command(CLI::App& parent, const GlobalOptions& global)
{
    auto* app = parent.add_subcommand("simulate", "simulate a G-code program on a stock");
    auto options = std::make_shared<SimulateOptions>();
    add_options(*app, *options);
    return {app, [options, &global] { return run_simulate(*options, global); }};
}

} // namespace basso::cli
