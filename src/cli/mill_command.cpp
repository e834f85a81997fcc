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
#include "basso/toolpath/scallop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace basso::cli {

namespace {

struct MillOptions {
    std::string input, output, post, tool, tools, rough_tool, rest_from;
    GridSizeOptions grid;
    std::optional<double> depth, stepdown, allowance, feed, plunge, rpm, safe_z, grid_mm, ramp;
    std::optional<double> rest_min, rest_margin, scallop;
    std::string stepover = number_text(toolpath::default_stepover_percent) + "%";
    double angle = 0.0, tolerance = toolpath::default_tolerance_mm, margin = 0.0;
    double max_gcode_mb = default_max_gcode_mb;
    std::string pattern = "zigzag", boundary = "stock", direction = "climb";
    std::string surface = "triangles";
    std::string toolpath_png;
    bool die = false, force = false, no_arcs = false;
};

/// What plan_mill and the other library calls name -> this command's options.
const SettingNames mill_flags = {
    {"stepover", "--stepover"},
    {"scallop", "--scallop"},
    {"rough stepover", "--rough-tool"},
    {"rough tool", "--rough-tool"},
    {"finish tool", "--tool"},
    {"stepdown", "--stepdown"},
    {"allowance", "--allowance"},
    {"tolerance", "--tolerance"},
    {"feed", "--feed"},
    {"plunge", "--plunge"},
    {"rpm", "--rpm"},
    {"rough feed", "--feed"},
    {"rough plunge", "--plunge"},
    {"rough rpm", "--rpm"},
    {"safe z", "--safe-z"},
    {"angle", "--angle"},
    {"ramp", "--ramp"},
    {"pattern", "--pattern"},
    {"boundary", "--boundary"},
    {"margin", "--margin"},
    {"grid", "--grid"},
    {"post", "--post"},
    {"rest", "--rest-from"},
    {"rest min", "--rest-min"},
    {"rest margin", "--rest-margin"},
};

std::string with_default(const std::string& text, double value, const std::string& more = "")
{
    return text + " (default " + number_text(value) + more + ")";
}

void add_options(CLI::App& app, MillOptions& o)
{
    using namespace toolpath;
    app.add_option("RELIEF", o.input, "relief height field, heights in mm (.exr .pfm .png)")
        ->required();
    app.add_option("-o,--output", o.output,
                   "G-code program (one file per tool if the post cannot change tools)")
        ->required();
    app.add_option("--post", o.post, "post-processor: a name (see basso posts) or FILE.toml")
        ->required();
    app.add_option("--tool", o.tool,
                   "finishing cutter SPEC (flat:D ball:D bull:D:r vbit:D:ANGLE "
                   "taper:TIPD:ANGLE[:SHANKD], mm/deg) or a name from --tools")
        ->required();
    app.add_option("--tools", o.tools, "tool library (TOML)");
    app.add_option("--rough-tool", o.rough_tool,
                   "roughing cutter (flat or ball): constant-Z layers before finishing");
    o.grid.add_to(app);
    app.add_option("--depth", o.depth, "rescale the relief to this depth in mm");
    CLI::Option* stepover =
        app.add_option("--stepover", o.stepover,
                       with_default("finishing stepover in mm or N% of the tool diameter",
                                    default_stepover_percent, "%"));
    app.add_option("--scallop", o.scallop,
                   "finishing scallop (cusp) height in mm instead of a stepover: ball, bull, "
                   "taper and vbit; lines 2 * r(MM) apart, r the tool's radius at that height "
                   "(the flat-ground rule)")
        ->excludes(stepover);
    app.add_option("--stepdown", o.stepdown,
                   "roughing layer depth in mm (default " +
                       number_text(100 * default_rough_stepdown_fraction) +
                       "% of the roughing tool diameter); contour pattern: Z spacing (default " +
                       number_text(100 * default_contour_stepdown_fraction) + "% of the stepover)");
    app.add_option(
        "--allowance", o.allowance,
        with_default("material roughing leaves above the relief, mm", default_allowance_mm));
    app.add_option("--angle", o.angle, "raster direction in degrees from +X (default 0)");
    app.add_option("--pattern", o.pattern,
                   "zigzag (default) | oneway | cross | contour | pencil (rest finishing along the "
                   "creases the --rest-from tools left, then a zigzag over what remains)")
        ->check(CLI::IsMember({"zigzag", "oneway", "cross", "contour", "pencil"}));
    app.add_option("--direction", o.direction,
                   "one-way passes: climb (default) | conventional (M3 spindle)")
        ->check(CLI::IsMember({"climb", "conventional"}));
    app.add_option("--surface", o.surface,
                   "finishing rasters exact for the triangulated surface relief.stl shows "
                   "(triangles, default) or for the cell centres only (points: faster, may dip "
                   "below the faces between centres)")
        ->check(CLI::IsMember({"points", "triangles"}));
    app.add_option("--tolerance", o.tolerance,
                   "mm the path may rise above the surface (10% of it below; default " +
                       number_text(default_tolerance_mm) + ")");
    app.add_option("--feed", o.feed,
                   with_default("cutting feed, mm/min", default_feed_mm_min,
                                ", or each tool's from the library"));
    app.add_option("--plunge", o.plunge,
                   with_default("plunge feed, mm/min", default_plunge_mm_min,
                                ", or each tool's from the library"));
    app.add_option(
        "--rpm", o.rpm,
        with_default("spindle speed, rev/min", default_rpm, ", or each tool's from the library"));
    app.add_option(
        "--ramp", o.ramp,
        "entry ramp after a retract, degrees from horizontal along the next pass (0 = plunge; "
        "default 5 for roughing and flat/bull finishing, plunge for ball/taper/vbit)");
    app.add_option("--safe-z", o.safe_z,
                   with_default("retract height above the stock top, mm", default_safe_z_mm));
    app.add_option("--boundary", o.boundary,
                   "stock (default) | silhouette | circle | circle:D (mm)");
    app.add_option("--margin", o.margin,
                   "mm: stock boundary inset; silhouette / circle grown outward (default 0)");
    app.add_flag("--die", o.die, "cut the negative of the relief, mirrored in X (a striking die)");
    app.add_option(
        "--grid", o.grid_mm,
        "resample the relief to this machine grid in mm (default: the relief's own grid; raster "
        "lines between cell rows when whole cells would lose > 10 % of the stepover)");
    app.add_option("--rest-from", o.rest_from,
                   "rest finishing: SPEC[,SPEC...] of the tools that already finished this "
                   "relief; cut only where this tool leaves less than they did");
    app.add_option("--rest-min", o.rest_min,
                   "rest finishing: material (mm) the earlier tools leave above this tool's "
                   "surface that counts as rest (default " +
                       number_text(toolpath::default_rest_min_tolerances) + "x --tolerance)");
    app.add_option("--rest-margin", o.rest_margin,
                   "rest finishing: grow the rest region by this much, mm (default the tool's "
                   "tip radius)");
    app.add_option("--toolpath-png", o.toolpath_png,
                   "draw the toolpath over the shaded relief (.png)");
    app.add_flag("--no-arcs", o.no_arcs, "fit lines only (no G2/G3, no G5 splines on contours)");
    app.add_flag("--force", o.force, "cut even if the relief is deeper than the flute length");
    app.add_option("--max-gcode-mb", o.max_gcode_mb,
                   "refuse to write a program larger than this (MB, default " +
                       number_text(default_max_gcode_mb) + ")")
        ->check(CLI::PositiveNumber);
}

std::vector<std::filesystem::path> post_dirs()
{
    return {BASSO_POST_DIR, BASSO_INSTALLED_POST_DIR};
}

struct Tools {
    tool::ToolEntry finish;
    std::optional<tool::ToolEntry> rough;
    std::vector<tool::Cutter> rest_from;
};

/// The comma-separated SPECs or names of --rest-from.
std::vector<tool::Cutter> rest_tools(const std::string& list, const tool::ToolLibrary* library)
{
    std::vector<tool::Cutter> out;
    for (const tool::ToolEntry& t : tool::resolve_tool_list(list, library, "--rest-from"))
        out.push_back(t.cutter);
    return out;
}

Tools resolve_tools(const MillOptions& o)
{
    std::optional<tool::ToolLibrary> library;
    if (!o.tools.empty())
        library = tool::load_tool_library(o.tools);
    Tools t{tool::resolve_tool(o.tool, library ? &*library : nullptr, "--tool"), std::nullopt, {}};
    if (!o.rough_tool.empty())
        t.rough = tool::resolve_tool(o.rough_tool, library ? &*library : nullptr, "--rough-tool");
    if (!o.rest_from.empty())
        t.rest_from = rest_tools(o.rest_from, library ? &*library : nullptr);
    return t;
}

/// Planning on a --grid of rows x cols cells must fit the memory budget.
void check_grid_memory(const MemoryBudget& budget, double rows, double cols, double grid_mm)
{
    require_memory(budget, toolpath::estimated_planning_bytes(rows * cols), "--grid",
                   "a machine grid of " + number_text(grid_mm) + " mm cells (" +
                       cells_text(cols, rows) + ")",
                   [&](double share) {
                       return "cells of " + coarser_pixel(grid_mm, share) + " mm or larger fit";
                   });
}

HeightField load_relief(const MillOptions& o, const toolpath::MillJob& job,
                        const GlobalOptions& global)
{
    const bool quiet = global.quiet;
    HeightField field = io::read_depth_image(o.input);
    o.grid.apply(field);
    if (!field.pixel_known())
        throw InputError("--pixel",
                         o.input + " does not say its pixel size: give --pixel MM or --size-mm W");
    if (o.depth)
        rescale_to_depth(field, *o.depth);
    if (o.grid_mm) {
        const double grid = require_positive(*o.grid_mm, "--grid");
        check_grid_memory({global.max_memory_gb, quiet},
                          std::max(1.0, std::round(field.height_mm() / grid)),
                          std::max(1.0, std::round(field.width_mm() / grid)), grid);
        field = morph::resample(field, grid);
    } else {
        field = naming_settings(mill_flags, [&] {
            return to_machine_grid(field, job.stepover_mm, o.pattern != "contour", o.angle, quiet);
        });
    }
    return place_relief(field, o.die);
}

void check_flutes(const MillOptions& o, const Tools& t, double depth)
{
    for (const tool::ToolEntry* e : {&t.finish, t.rough ? &*t.rough : nullptr}) {
        if (!e)
            continue;
        const char* opt = e == &t.finish ? "--tool" : "--rough-tool";
        try {
            if (!o.force)
                toolpath::require_flute_reach(e->cutter, depth, opt);
        } catch (const InputError& error) {
            throw InputError(error.source(), error.problem() + " (--force to cut anyway)");
        }
    }
}

/// The job as the options give it; plan_mill validates it (validate_mill_job).
toolpath::MillJob make_job(const MillOptions& o, const Tools& t)
{
    toolpath::MillJob job;
    job.name = std::filesystem::path(o.input).stem().string();
    job.finish_tool = t.finish.cutter;
    job.finish_description = t.finish.cutter.describe();
    if (o.scallop) {
        job.scallop_mm = *o.scallop;
        job.stepover_mm = naming_settings(mill_flags, [&] {
            return toolpath::stepover_for_scallop(t.finish.cutter, *o.scallop);
        });
    } else {
        job.stepover_mm =
            parse_length_or_percent(o.stepover, "--stepover").resolve(t.finish.cutter.diameter());
    }
    job.tolerance_mm = o.tolerance;
    job.surface =
        o.surface == "triangles" ? toolpath::Surface::triangles : toolpath::Surface::points;
    job.angle_deg = o.angle;
    job.pattern = naming_settings(mill_flags, [&] { return toolpath::parse_pattern(o.pattern); });
    job.climb = o.direction == "climb";
    const toolpath::GivenCuttingData given{o.feed, o.plunge, o.rpm};
    job.finish_cutting = toolpath::cutting_data(given, t.finish);
    job.safe_z_mm = o.safe_z.value_or(toolpath::default_safe_z_mm);
    job.allowance_mm = o.allowance.value_or(toolpath::default_allowance_mm);
    job.boundary =
        naming_settings(mill_flags, [&] { return toolpath::parse_boundary(o.boundary); });
    job.boundary.margin_mm = o.margin;
    job.arcs = !o.no_arcs;
    if (o.ramp) // negative means "the default" to plan_mill, not to --ramp
        job.ramp_deg = *o.ramp < 0 ? std::numeric_limits<double>::quiet_NaN() : *o.ramp;
    job.stepdown_mm = o.stepdown;
    if (t.rough) {
        job.rough_tool = t.rough->cutter;
        job.rough_description = t.rough->cutter.describe();
        job.rough_cutting = toolpath::cutting_data(given, *t.rough);
    }
    job.rest.enabled = !t.rest_from.empty();
    job.rest.from = t.rest_from;
    if (o.rest_min) // negative means "the default" to plan_mill, not to --rest-min
        job.rest.min_mm = *o.rest_min < 0 ? std::numeric_limits<double>::quiet_NaN() : *o.rest_min;
    if (o.rest_margin)
        job.rest.margin_mm =
            *o.rest_margin < 0 ? std::numeric_limits<double>::quiet_NaN() : *o.rest_margin;
    if ((o.rest_min || o.rest_margin) && !job.rest.enabled)
        throw InputError(o.rest_min ? "--rest-min" : "--rest-margin",
                         "applies to rest finishing only: give --rest-from");
    naming_settings(mill_flags, [&] { toolpath::validate_mill_job(job); });
    return job;
}

std::size_t write_programs(const MillOptions& o, const toolpath::Program& program,
                           const gcode::Post& post, bool quiet, std::size_t& file_count)
{
    const auto files = gcode::write_gcode(program, post);
    double total = 0.0;
    for (const auto& f : files)
        total += static_cast<double>(f.text.size());
    check_program_size(total, o.max_gcode_mb, "--max-gcode-mb",
                       "--tolerance " + number_text(o.tolerance) + " mm, " +
                           (o.scallop ? "--scallop " + number_text(*o.scallop) + " mm"
                                      : "--stepover " + o.stepover),
                       quiet);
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
    const gcode::Post post =
        naming_settings(mill_flags, [&] { return gcode::load_post(o.post, post_dirs()); });
    const Tools tools = resolve_tools(o);
    toolpath::MillJob job = make_job(o, tools); // checked before the relief is loaded
    naming_settings(mill_flags, [&] {
        gcode::require_writable_tolerance(post, job.tolerance_mm);
        try {
            gcode::require_writable_stepover(post, job.stepover_mm);
        } catch (const InputError& e) {
            if (!o.scallop)
                throw;
            throw InputError("scallop", e.problem()); // the stepover came from it
        }
    });
    job.splines = post.splines.mode == gcode::SplineMode::g5; // contours: G5 where the post has it
    if (job.scallop_mm > 0 && !global.quiet)
        std::fprintf(stderr,
                     "mill: --scallop %s mm: raster lines %s mm apart on flat ground, a cross "
                     "pass where steeper\n",
                     number_text(job.scallop_mm).c_str(), number_text(job.stepover_mm).c_str());
    const HeightField relief = load_relief(o, job, global);
    const auto range = std::minmax_element(relief.heights().begin(), relief.heights().end());
    const double depth = std::max(1e-3, static_cast<double>(*range.second - *range.first));
    check_flutes(o, tools, depth);
    job.stock_depth_mm = depth;
    require_planning_memory({global.max_memory_gb, global.quiet}, relief.rows(), relief.cols(),
                            relief.pixel(), job, "--stepover");
    toolpath::MillPlan plan = naming_settings(mill_flags, [&] {
        return toolpath::plan_mill(relief, job, console_progress(global.quiet));
    });
    plan.stats.seconds = estimate_seconds(plan.program, post); // the one estimate, as written
    plan.program.estimated_seconds = plan.stats.seconds;
    std::size_t file_count = 0;
    const std::size_t bytes = write_programs(o, plan.program, post, global.quiet, file_count);
    if (!o.toolpath_png.empty())
        write_toolpath_png(o.toolpath_png, relief, plan.program);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("mill: %zu passes, %zu moves, cut %.3f m, %d retracts, est. %.1f min, "
                "%zu file%s %.1f kB (%s) -> %s\n",
                plan.stats.passes, plan.stats.moves, plan.stats.cut_length_mm / 1000.0,
                plan.stats.links.retracts, plan.stats.seconds / 60.0, file_count,
                file_count == 1 ? "" : "s", static_cast<double>(bytes) / 1000.0,
                format_seconds(seconds).c_str(), o.output.c_str());
    if (job.scallop_mm > 0)
        std::printf("mill: scallop %s mm: lines %s mm apart, steep cross pass on %zu of %zu cells "
                    "(%.1f %%)\n",
                    number_text(job.scallop_mm).c_str(), number_text(job.stepover_mm).c_str(),
                    plan.stats.steep_cells, relief.size(),
                    100.0 * static_cast<double>(plan.stats.steep_cells) /
                        static_cast<double>(std::max<std::size_t>(1, relief.size())));
    if (job.rest.enabled)
        std::printf("mill: rest region %zu of %zu cells (%.1f %%), %d links straight, %d lifted\n",
                    plan.stats.rest_cells, relief.size(),
                    100.0 * static_cast<double>(plan.stats.rest_cells) /
                        static_cast<double>(std::max<std::size_t>(1, relief.size())),
                    plan.stats.links.direct, plan.stats.links.stay_down);
    if (job.pattern == toolpath::FinishPattern::pencil)
        std::printf("mill: pencil %zu passes along the creases\n", plan.stats.pencil_passes);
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
