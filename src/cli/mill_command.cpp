// basso mill: roughing and finishing toolpaths for a relief, as G-code.
#include "app.hpp"
#include "common.hpp"
#include "mill_support.hpp"

#include "basso/core/error.hpp"
#include "basso/core/output_file.hpp"
#include "basso/core/units.hpp"
#include "basso/gcode/post.hpp"
#include "basso/gcode/writer.hpp"
#include "basso/io/depth_image.hpp"
#include "basso/morph/resample.hpp"
#include "basso/tool/tool_library.hpp"
#include "basso/toolpath/plan.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

namespace basso::cli {

namespace {

struct MillOptions {
    std::string input, output, post, tool, tools, rough_tool;
    GridSizeOptions grid;
    std::optional<double> depth, stepdown, allowance, feed, plunge, rpm, safe_z, grid_mm, ramp;
    std::string stepover = "10%";
    double angle = 0.0, tolerance = 0.01, margin = 0.0;
    std::string pattern = "zigzag", boundary = "stock", direction = "climb";
    std::string toolpath_png;
    bool die = false, force = false, no_arcs = false;
};

void add_options(CLI::App& app, MillOptions& o)
{
    app.add_option("RELIEF", o.input, "relief height field, heights in mm (.exr .pfm .png)")->required();
    app.add_option("-o,--output", o.output, "G-code program (one file per tool if the post cannot change tools)")->required();
    app.add_option("--post", o.post, "post-processor: a name (see basso posts) or FILE.toml")->required();
    app.add_option("--tool", o.tool, "finishing cutter SPEC (flat:D ball:D bull:D:r vbit:D:ANGLE taper:TIPD:ANGLE[:SHANKD], mm/deg) or a name from --tools")->required();
    app.add_option("--tools", o.tools, "tool library (TOML)");
    app.add_option("--rough-tool", o.rough_tool, "roughing cutter (flat or ball): constant-Z layers before finishing");
    o.grid.add_to(app);
    app.add_option("--depth", o.depth, "rescale the relief to this depth in mm");
    app.add_option("--stepover", o.stepover, "finishing stepover in mm or N% of the tool diameter (default 10%)");
    app.add_option("--stepdown", o.stepdown, "roughing layer depth in mm (default 40% of the roughing tool diameter); contour pattern: Z spacing (default stepover/2)");
    app.add_option("--allowance", o.allowance, "material roughing leaves above the relief, mm (default 0.2)");
    app.add_option("--angle", o.angle, "raster direction in degrees from +X (default 0)");
    app.add_option("--pattern", o.pattern, "zigzag (default) | oneway | cross | contour")
        ->check(CLI::IsMember({"zigzag", "oneway", "cross", "contour"}));
    app.add_option("--direction", o.direction, "one-way passes: climb (default) | conventional (M3 spindle)")
        ->check(CLI::IsMember({"climb", "conventional"}));
    app.add_option("--tolerance", o.tolerance, "mm the path may rise above the surface (10% of it below; default 0.01)");
    app.add_option("--feed", o.feed, "cutting feed, mm/min (default 1000, or the tool library's)");
    app.add_option("--plunge", o.plunge, "plunge feed, mm/min (default 300)");
    app.add_option("--rpm", o.rpm, "spindle speed, rev/min (default 18000)");
    app.add_option("--ramp", o.ramp, "entry ramp after a retract, degrees from horizontal along the next pass (0 = plunge; default 5 for roughing and flat/bull finishing, plunge for ball/taper/vbit)");
    app.add_option("--safe-z", o.safe_z, "retract height above the stock top, mm (default 5)");
    app.add_option("--boundary", o.boundary, "stock (default) | silhouette | circle | circle:D (mm)");
    app.add_option("--margin", o.margin, "mm: stock boundary inset; silhouette / circle grown outward (default 0)");
    app.add_flag("--die", o.die, "cut the negative of the relief, mirrored in X (a striking die)");
    app.add_option("--grid", o.grid_mm, "resample the relief to this machine grid in mm (default: the relief's own grid, refined by an odd factor when raster lines k cells apart would lose > 10 % of the stepover)");
    app.add_option("--toolpath-png", o.toolpath_png, "draw the toolpath over the shaded relief (.png)");
    app.add_flag("--no-arcs", o.no_arcs, "fit lines only (no G2/G3, no G5 splines on contours)");
    app.add_flag("--force", o.force, "cut even if the relief is deeper than the flute length");
}

std::vector<std::filesystem::path> post_dirs()
{
    return {BASSO_POST_DIR, BASSO_INSTALLED_POST_DIR};
}

struct Tools {
    tool::ToolEntry finish;
    std::optional<tool::ToolEntry> rough;
};

Tools resolve_tools(const MillOptions& o)
{
    std::optional<tool::ToolLibrary> library;
    if (!o.tools.empty())
        library = tool::load_tool_library(o.tools);
    Tools t{tool::resolve_tool(o.tool, library ? &*library : nullptr, "--tool"), std::nullopt};
    if (!o.rough_tool.empty()) {
        t.rough = tool::resolve_tool(o.rough_tool, library ? &*library : nullptr, "--rough-tool");
        const auto shape = t.rough->cutter.shape();
        if (shape != tool::Shape::flat && shape != tool::Shape::ball)
            throw InputError("--rough-tool", "roughing needs a flat or ball end mill");
    }
    return t;
}

HeightField load_relief(const MillOptions& o, const Tools& t, bool quiet)
{
    HeightField field = io::read_depth_image(o.input);
    o.grid.apply(field);
    if (!field.pixel_known())
        throw InputError("--pixel", o.input + " does not say its pixel size: give --pixel MM or --size-mm W");
    if (o.depth)
        rescale_to_depth(field, *o.depth);
    if (o.grid_mm) {
        field = morph::resample(field, require_positive(*o.grid_mm, "--grid"));
    } else {
        const double stepover = parse_length_or_percent(o.stepover, "--stepover")
                                    .resolve(t.finish.cutter.diameter());
        field = to_machine_grid(field, stepover, o.pattern != "contour", o.angle, quiet);
    }
    return place_relief(field, o.die);
}

void check_job(const MillOptions& o, const Tools& t, const HeightField& relief, double depth)
{
    for (const tool::ToolEntry* e : {&t.finish, t.rough ? &*t.rough : nullptr}) {
        if (!e)
            continue;
        const char* opt = e == &t.finish ? "--tool" : "--rough-tool";
        if (e->cutter.diameter() > std::min(relief.width_mm(), relief.height_mm()))
            throw InputError(opt, e->cutter.describe() + " is larger than the stock (" +
                                      std::to_string(relief.width_mm()) + " x " +
                                      std::to_string(relief.height_mm()) + " mm)");
        const double flute = e->cutter.flute_length();
        if (flute > 0 && depth > flute && !o.force)
            throw InputError(opt, "the relief is " + std::to_string(depth) +
                                      " mm deep, deeper than the flute length " +
                                      std::to_string(flute) + " mm (--force to cut anyway)");
    }
}

double default_or(const std::optional<double>& given, double from_library, double fallback)
{
    return given ? *given : (from_library > 0 ? from_library : fallback);
}

toolpath::MillJob make_job(const MillOptions& o, const Tools& t, double depth)
{
    toolpath::MillJob job;
    job.name = std::filesystem::path(o.input).stem().string();
    job.finish_tool = t.finish.cutter;
    job.finish_description = t.finish.cutter.describe();
    const double diameter = t.finish.cutter.diameter();
    const double stepover = parse_length_or_percent(o.stepover, "--stepover").resolve(diameter);
    if (!(stepover > 0) || stepover > diameter)
        throw InputError("--stepover", "must be > 0 and at most the tool diameter (" +
                                           std::to_string(diameter) + " mm)");
    job.stepover_mm = stepover;
    job.tolerance_mm = require_positive(o.tolerance, "--tolerance");
    job.angle_deg = require_finite(o.angle, "--angle");
    job.pattern = toolpath::parse_pattern(o.pattern);
    job.climb = o.direction == "climb";
    job.feed_mm_min = require_positive(default_or(o.feed, t.finish.feed, 1000.0), "--feed");
    job.plunge_mm_min = require_positive(default_or(o.plunge, t.finish.plunge, 300.0), "--plunge");
    job.rpm = require_positive(default_or(o.rpm, t.finish.rpm, 18000.0), "--rpm");
    job.safe_z_mm = require_positive(o.safe_z.value_or(5.0), "--safe-z");
    job.allowance_mm = o.allowance.value_or(0.2);
    if (!(job.allowance_mm >= 0) || !std::isfinite(job.allowance_mm))
        throw InputError("--allowance", "must be 0 mm or more");
    job.boundary = toolpath::parse_boundary(o.boundary);
    job.boundary.margin_mm = require_finite(o.margin, "--margin");
    job.arcs = !o.no_arcs;
    if (o.ramp) {
        job.ramp_deg = *o.ramp;
        if (!(job.ramp_deg >= 0 && job.ramp_deg < 90))
            throw InputError("--ramp", "must be an angle from horizontal in [0, 90) degrees");
    }
    job.stock_depth_mm = depth;
    if (t.rough) {
        job.rough_tool = t.rough->cutter;
        job.rough_description = t.rough->cutter.describe();
        job.stepdown_mm = o.stepdown.value_or(0.4 * t.rough->cutter.diameter());
    } else {
        job.stepdown_mm = o.stepdown.value_or(0.5 * stepover);
    }
    require_positive(job.stepdown_mm, "--stepdown");
    return job;
}

std::size_t write_programs(const MillOptions& o, const toolpath::Program& program,
                           const gcode::Post& post, std::size_t& file_count)
{
    const auto files = gcode::write_gcode(program, post);
    const auto paths = gcode::gcode_file_paths(o.output, files);
    std::size_t bytes = 0;
    for (std::size_t k = 0; k < files.size(); ++k) {
        write_text_file(paths[k], files[k].text);
        bytes += files[k].text.size();
    }
    file_count = files.size();
    return bytes;
}

int run_mill(const MillOptions& o, const GlobalOptions& global)
{
    const auto start = std::chrono::steady_clock::now();
    check_output(o.output);
    if (!o.toolpath_png.empty())
        check_output(o.toolpath_png, {".png"});
    const gcode::Post post = gcode::load_post(o.post, post_dirs());
    const Tools tools = resolve_tools(o);
    const HeightField relief = load_relief(o, tools, global.quiet);
    const auto range = std::minmax_element(relief.heights().begin(), relief.heights().end());
    const double depth = std::max(1e-3, static_cast<double>(*range.second - *range.first));
    check_job(o, tools, relief, depth);
    toolpath::MillJob job = make_job(o, tools, depth);
    job.splines = post.splines.mode == gcode::SplineMode::g5; // contours: G5 where the post has it
    toolpath::MillPlan plan = toolpath::plan_mill(relief, job, console_progress(global.quiet));
    plan.stats.seconds = estimate_seconds(plan.program, post); // the one estimate, as written
    plan.program.estimated_seconds = plan.stats.seconds;
    std::size_t file_count = 0;
    const std::size_t bytes = write_programs(o, plan.program, post, file_count);
    if (!o.toolpath_png.empty())
        write_toolpath_png(o.toolpath_png, relief, plan.program);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("mill: %zu passes, %zu moves, cut %.3f m, %d retracts, est. %.1f min, "
                "%zu file%s %.1f kB (%s) -> %s\n",
                plan.stats.passes, plan.stats.moves, plan.stats.cut_length_mm / 1000.0,
                plan.stats.links.retracts, plan.stats.seconds / 60.0, file_count,
                file_count == 1 ? "" : "s", bytes / 1000.0, format_seconds(seconds).c_str(),
                o.output.c_str());
    return 0;
}

} // namespace

Command add_mill_command(CLI::App& parent, const GlobalOptions& global)
{
    CLI::App* app = parent.add_subcommand(
        "mill", "roughing and finishing toolpaths as G-code (mm; X0 Y0 lower-left, Z0 stock top)");
    auto options = std::make_shared<MillOptions>();
    add_options(*app, *options);
    return {app, [options, &global]() { return run_mill(*options, global); }};
}

} // namespace basso::cli
