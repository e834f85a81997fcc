// basso simulate: run any G-code program on a stock z-map (ARCHITECTURE.md).
#include "app.hpp"
#include "common.hpp"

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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <utility>

namespace basso::cli {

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
    std::string heatmap;
    std::string gouge_map;
    std::string leftover_map;
    double tolerance = 0.01;
    sim::TimeOptions time;
    gcode::InterpOptions interp;
    std::string subroutine_path;
    bool canon = false;
};

void add_options(CLI::App& app, SimulateOptions& o)
{
    app.add_option("PROGRAM", o.program, "G-code program (LinuxCNC, GRBL, Mach3, Fanuc style)")
        ->required();
    app.add_option("--tool", o.tool,
                   "cutter SPEC: flat:D ball:D bull:D:r vbit:D:ANGLE taper:... "
                   "(required)");
    app.add_option("--stock", o.stock,
                   "stock WxHxT in mm; X0 Y0 at its lower left, Z0 on top (required)");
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
    for (const auto& [value, name] : {std::pair{&o.tool, "--tool"}, std::pair{&o.stock, "--stock"},
                                      std::pair{&o.output, "--output"}})
        if (value->empty())
            throw InputError(name, "is required");
    check_output(o.output, {".exr"});
    for (const std::string* png : {&o.png, &o.heatmap})
        if (!png->empty())
            check_output(*png, {".png"});
    for (const std::string* exr : {&o.gouge_map, &o.leftover_map})
        if (!exr->empty())
            check_output(*exr, {".exr"});
    if (!o.report.empty())
        check_output(o.report, {".json"});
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

void print_summary(const sim::SimResult& r, const sim::Deviation* d,
                   const relief::DetailMeasure& detail, bool quiet)
{
    const sim::TimeEstimate& t = r.stats.time;
    std::printf("simulated %zu motions (%zu segments) on %d x %d cells\n", r.stats.motions,
                r.stats.segments, r.cut.cols(), r.cut.rows());
    std::printf("time: %s at feed rate (feed %s, rapid %s), %s with acceleration\n",
                format_seconds(t.total_s).c_str(), format_seconds(t.feed_s).c_str(),
                format_seconds(t.rapid_s).c_str(), format_seconds(t.accelerated_s).c_str());
    std::printf("removed %.1f mm^3, lowest Z %.4f mm\n", r.stats.removed_mm3, r.stats.lowest_z);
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

gcode::Program read_and_interpret(SimulateOptions o)
{
    for (std::size_t start = 0; start < o.subroutine_path.size();) {
        const std::size_t colon =
            std::min(o.subroutine_path.find(':', start), o.subroutine_path.size());
        if (colon > start)
            o.interp.subroutine_path.push_back(o.subroutine_path.substr(start, colon - start));
        start = colon + 1;
    }
    return gcode::interpret(read_program(o.program), o.program, o.interp);
}

int run_simulate(const SimulateOptions& o, const GlobalOptions& global)
{
    if (o.canon) {
        const std::string text = gcode::canonical_text(read_and_interpret(o));
        std::fwrite(text.data(), 1, text.size(), stdout);
        return 0;
    }
    check_options(o);
    const tool::Cutter cutter = tool::parse_cutter_spec(o.tool, "--tool");
    sim::StockSpec stock = sim::parse_stock_size(o.stock, "--stock");
    std::optional<HeightField> target;
    std::vector<std::uint8_t> silhouette; // the target's foreground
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
    const gcode::Program program = read_and_interpret(o);

    sim::SimOptions options;
    options.time = o.time;
    const sim::SimResult result = naming_settings({{"stock", "--stock"}}, [&] {
        return sim::simulate(program, cutter, stock, options, console_progress(global.quiet));
    });
    std::unique_ptr<sim::Deviation> deviation;
    if (target)
        deviation = std::make_unique<sim::Deviation>(
            sim::compare_with_target(result, program, *target, o.tolerance));
    const relief::DetailMeasure detail =
        deviation ? cut_detail(*target, silhouette, *deviation) : relief::DetailMeasure{};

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
    if (!o.report.empty()) {
        sim::ReportInput input{
            o.program, &result,         &cutter, &stock,
            &options,  deviation.get(), 200,     deviation ? detail_json(detail) : ""};
        write_text_file(o.report, sim::report_json(input));
    }
    print_summary(result, deviation.get(), detail, global.quiet);
    return 0;
}

} // namespace

Command add_simulate_command(CLI::App& parent, const GlobalOptions& global)
{
    auto* app = parent.add_subcommand("simulate", "simulate a G-code program on a stock");
    auto options = std::make_shared<SimulateOptions>();
    add_options(*app, *options);
    return {app, [options, &global] { return run_simulate(*options, global); }};
}

} // namespace basso::cli
