#include "basso/toolpath/plan.hpp"

#include "basso/core/error.hpp"
#include "basso/core/linearize.hpp"
#include "basso/core/units.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/toolpath/contour.hpp"
#include "basso/toolpath/pencil.hpp"
#include "basso/toolpath/roughing.hpp"
#include "basso/toolpath/scallop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace basso::toolpath {

namespace {

void require_cutting_data(const CuttingData& data, const std::string& prefix)
{
    require_positive(data.feed_mm_min, prefix + "feed");
    require_positive(data.plunge_mm_min, prefix + "plunge");
    require_positive(data.rpm, prefix + "rpm");
}

/// > 0 and at most the diameter of `cutter`.
void require_stepover(double stepover_mm, const tool::Cutter& cutter, const char* setting)
{
    const double d = cutter.diameter();
    if (!(stepover_mm > 0) || !std::isfinite(stepover_mm) || stepover_mm > d)
        throw InputError(setting, "must be > 0 and at most the tool diameter (" +
                                      std::to_string(d) + " mm)");
}

/// A tool wider than the stock cannot cut inside it.
void require_fits(const tool::Cutter& cutter, const HeightField& relief, const char* setting)
{
    if (cutter.diameter() > std::min(relief.width_mm(), relief.height_mm()))
        throw InputError(setting, cutter.describe() + " is larger than the stock (" +
                                      std::to_string(relief.width_mm()) + " x " +
                                      std::to_string(relief.height_mm()) + " mm)");
}

} // namespace

FinishPattern parse_pattern(const std::string& text)
{
    if (text == "zigzag")
        return FinishPattern::zigzag;
    if (text == "oneway")
        return FinishPattern::oneway;
    if (text == "cross")
        return FinishPattern::cross;
    if (text == "contour")
        return FinishPattern::contour;
    if (text == "pencil")
        return FinishPattern::pencil;
    throw InputError("pattern", "'" + text + "' is not zigzag, oneway, cross, contour or pencil");
}

ProfileParams profile_params(double tolerance_mm, double step_mm)
{
    ProfileParams p;
    p.step_mm = step_mm;
    p.below_mm = 0.03 * tolerance_mm;
    p.above_mm = 0.3 * tolerance_mm;
    p.lift_mm = 0.1 * tolerance_mm; // a third of above_mm
    p.min_step_mm = std::min(0.002, step_mm / 4);
    return p;
}

double stepdown_of(const MillJob& job)
{
    if (job.stepdown_mm)
        return *job.stepdown_mm;
    return job.rough_tool ? default_rough_stepdown_fraction * job.rough_tool->diameter()
                          : default_contour_stepdown_fraction * job.stepover_mm;
}

void validate_mill_job(const MillJob& job)
{
    require_stepover(job.stepover_mm, job.finish_tool, "stepover");
    if (job.rough_tool) {
        const tool::Shape shape = job.rough_tool->shape();
        if (shape != tool::Shape::flat && shape != tool::Shape::ball)
            throw InputError("rough tool", "roughing needs a flat or ball end mill, not " +
                                               job.rough_tool->describe());
        if (job.rough_stepover_mm != 0.0)
            require_stepover(job.rough_stepover_mm, *job.rough_tool, "rough stepover");
        require_cutting_data(job.rough_cutting, "rough ");
    }
    if (!(job.allowance_mm >= 0) || !std::isfinite(job.allowance_mm))
        throw InputError("allowance", "must be 0 mm or more");
    require_positive(stepdown_of(job), "stepdown");
    require_positive(job.tolerance_mm, "tolerance");
    require_cutting_data(job.finish_cutting, "");
    require_positive(job.safe_z_mm, "safe z");
    require_finite(job.angle_deg, "angle");
    if (!(job.ramp_deg < 90.0) || std::isnan(job.ramp_deg))
        throw InputError("ramp", "must be an angle from horizontal in [0, 90) degrees");
    require_finite(job.boundary.margin_mm, "margin");
    if (job.pattern == FinishPattern::pencil && !job.rest.enabled)
        throw InputError("pattern", "pencil follows the creases earlier tools left: it is a rest "
                                    "operation and needs their tools or stock");
    if (job.rest.enabled) {
        if (job.rough_tool)
            throw InputError("rest", "a rest operation follows finishing, not roughing");
        if (!job.rest.left && job.rest.from.empty())
            throw InputError("rest", "needs the tools that finished the relief before");
        // < 0 is "the default"; NaN is how a front end says a negative value was given.
        if (!std::isfinite(job.rest.min_mm) && !(job.rest.min_mm < 0))
            throw InputError("rest min", "must be 0 mm or more");
        if (!std::isfinite(job.rest.margin_mm) && !(job.rest.margin_mm < 0))
            throw InputError("rest margin", "must be 0 mm or more");
    }
}

void require_flute_reach(const tool::Cutter& cutter, double depth_mm, const std::string& setting)
{
    const double flute = cutter.flute_length();
    if (flute > 0 && depth_mm > flute)
        throw InputError(setting, "the relief is " + std::to_string(depth_mm) +
                                      " mm deep, deeper than the flute length " +
                                      std::to_string(flute) + " mm");
}

FitParams fit_params(double tolerance_mm)
{
    FitParams f;
    f.below_mm = 0.04 * tolerance_mm;
    f.above_mm = 0.6 * tolerance_mm;
    return f;
}

namespace {

/// Posts round to 0.001 mm: a 1 um wider footprint keeps every vertical move
/// at a drop-cutter jump on its safe side after rounding.
constexpr double rim_margin_mm = 0.001;

std::vector<FittedPass> fit_all(const std::vector<Pass>& passes, const FitParams& fit)
{
    std::vector<FittedPass> out(passes.size());
#pragma omp parallel for schedule(dynamic, 8)
    for (std::size_t k = 0; k < passes.size(); ++k)
        out[k] = fit_pass(passes[k], fit);
    return out;
}

Toolpath operation_start(int tool, double rpm)
{
    Toolpath path;
    path.tool(tool);
    path.spindle(SpindleDirection::clockwise, rpm);
    return path;
}

/// What a machinist expects from a roughing end mill entering the stock.
constexpr double default_ramp_deg = 5.0;

LinkParams link_params(const MillJob& job, const CuttingData& cutting, const HeightField& relief,
                       double offset)
{
    LinkParams l;
    l.safe_z_mm = job.safe_z_mm;
    l.clearance_mm = std::min(0.5, 0.5 * job.safe_z_mm);
    l.offset_mm = offset;
    l.sample_mm = std::max(relief.pixel(), 0.02);
    // Long stay-down links crawl at feed rate; beyond a few stepovers a retract is faster.
    l.max_stay_down_mm = std::max(5.0, 4.0 * job.stepover_mm);
    l.feed_mm_min = cutting.feed_mm_min;
    l.plunge_mm_min = cutting.plunge_mm_min;
    // Roughing, and every operation when the angle is given.
    l.ramp_deg = job.ramp_deg >= 0 ? job.ramp_deg : default_ramp_deg;
    l.below_mm = 0.07 * job.tolerance_mm;
    return l;
}

std::string grid_comment(double grid_mm, double spacing_mm)
{
    char text[96];
    std::snprintf(text, sizeof text, "machine grid %.6g mm, raster lines %.6g mm apart", grid_mm,
                  spacing_mm);
    return text;
}

std::string scallop_comment(double scallop_mm, double stepover_mm, std::size_t steep,
                            std::size_t cells)
{
    char text[160];
    std::snprintf(text, sizeof text,
                  "scallop %.6g mm: stepover %.6g mm, steep cross pass on %zu of %zu cells "
                  "(%.1f %%)",
                  scallop_mm, stepover_mm, steep, cells,
                  100.0 * static_cast<double>(steep) /
                      static_cast<double>(std::max<std::size_t>(1, cells)));
    return text;
}

double seconds_since(std::chrono::steady_clock::time_point& t)
{
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - t).count();
    t = now;
    return s;
}

/// Raster points ride this fraction of the tolerance above the drop-cutter.
/// The rule allows the whole tolerance above but only 10 % below, and over a
/// convex stretch every chord or arc lies below its end points: lifted points
/// give the fit that room, so one move spans several times more of a hill
/// (the 640x820 benchmark job: 505 kB -> 218 kB of G-code) while the cut
/// stays within 0.25 + 0.3 (profile) + 0.35 (fit) = 0.9 of the tolerance above.
constexpr double raster_lift = 0.25;
/// Of the room under the lifted points, this fraction of the tolerance goes to
/// the profile's chords (fewer bisections: the 640x820 job plans in 0.08 s
/// instead of 0.13 s) and the rest to the fit; below stays 0.03 + 0.04 = 0.07.
constexpr double raster_lift_to_profile = 0.1;

/// Lifts every point of `passes` by `lift_mm` and lets the fit use the room,
/// less `profile_share_mm` the profile already used.
void ride_above(std::vector<Pass>& passes, double lift_mm, double profile_share_mm, FitParams& fit)
{
    for (Pass& pass : passes)
        for (Vec3& p : pass.points)
            p.z += lift_mm;
    fit.below_mm += lift_mm - profile_share_mm;
    fit.above_mm -= lift_mm;
}

/// Finishing links: a ball, tapered ball or V-bit plunges by default (they
/// cut at the centre), a flat or bull end mill ramps.
LinkParams finish_link_params(const MillJob& job, const HeightField& relief)
{
    LinkParams l = link_params(job, job.finish_cutting, relief, 0.0);
    const tool::Shape shape = job.finish_tool.shape();
    if (job.ramp_deg < 0 && shape != tool::Shape::flat && shape != tool::Shape::bull)
        l.ramp_deg = 0.0;
    return l;
}

Operation roughing(const HeightField& relief, const MillJob& job, const Boundary& boundary,
                   MillStats& stats)
{
    const tool::Cutter& cutter = *job.rough_tool;
    const DropCutter drop(relief, cutter, rim_margin_mm);
    RoughParams r;
    r.stepdown_mm = stepdown_of(job);
    r.allowance_mm = job.allowance_mm;
    r.stepover_mm = job.rough_stepover_mm > 0
                        ? job.rough_stepover_mm
                        : default_rough_stepover_percent / 100.0 * cutter.diameter();
    const std::vector<Pass> passes = roughing_passes(drop, boundary, r);
    FitParams fit = fit_params(job.tolerance_mm);
    fit.arcs = false;
    Operation op{"roughing " + cutter.describe(), operation_start(1, job.rough_cutting.rpm)};
    LinkParams links = link_params(job, job.rough_cutting, relief, job.allowance_mm);
    links.max_stay_down_mm = std::max(5.0, 2.0 * r.stepover_mm);
    link_passes(op.path, fit_all(passes, fit), drop, links, &stats.links);
    stats.passes += passes.size();
    return op;
}

/// The longest gap between rest pieces of one raster line that is cut
/// through on the surface (close_gaps, bridge_gaps). Measured on the armadillo rest pass
/// (taper 0.5, stepover 0.12): 0 mm 40.1 min, 1 mm 37.9, 2 mm 38.9, 4 mm 41.5.
double rest_bridge_mm(const MillJob& job)
{
    return std::max(1.0, 8.0 * job.stepover_mm);
}

/// Rest raster lines: with lines along X or Y (zigzag, oneway, pencil's
/// zigzag), each piece of the region is cut along the axis that crosses it in
/// fewer runs (RestRegion::split_by_runs): a thin band along Y gets a few long
/// Y lines, not many short X pieces, each a turn and a link.
std::vector<Pass> rest_raster(const DropCutter& drop, const Boundary& boundary,
                              const RasterParams& r, FinishPattern pattern,
                              const RestRegion& region, double bridge_mm)
{
    const double turns = r.angle_deg / 90.0;
    if (pattern == FinishPattern::cross || std::fabs(turns - std::round(turns)) > 1e-9)
        return bridge_gaps(raster_passes(drop, boundary, r), drop, bridge_mm, r.profile);
    const bool x_lines = static_cast<long>(std::round(turns)) % 2 == 0;
    const RestSplit parts = split_by_runs(region);
    // Short gaps closed on the grid: the fast grid profiles cut over them.
    const RestRegion rows = close_gaps(parts.along_rows, true, bridge_mm);
    const RestRegion cols = close_gaps(parts.along_cols, false, bridge_mm);
    RasterParams along = r, across = r;
    along.region = x_lines ? &rows : &cols;
    across.region = x_lines ? &cols : &rows;
    across.angle_deg = r.angle_deg + 90.0;
    across.progress = {};
    std::vector<Pass> out = raster_passes(drop, boundary, along);
    std::vector<Pass> more = raster_passes(drop, boundary, across);
    out.insert(out.end(), std::make_move_iterator(more.begin()),
               std::make_move_iterator(more.end()));
    return out;
}

Operation finishing(const HeightField& relief, const MillJob& job, const Boundary& boundary,
                    int tool, MillStats& stats, const Progress& progress, const RestRegion* region)
{
    auto clock = std::chrono::steady_clock::now();
    // Contours stay on the points for now: their level sets and XY curve
    // checks on the triangles (segment_bound per face) are far too slow yet.
    const Surface surface = job.pattern == FinishPattern::contour ? Surface::points : job.surface;
    const DropCutter drop(relief, job.finish_tool, rim_margin_mm, surface);
    stats.timings.setup_s += seconds_since(clock);
    const double step = std::min(relief.pixel(), 0.5);
    std::vector<Pass> passes;
    std::optional<PencilPlan> pencil; // pattern pencil: its passes and what they leave
    if (job.pattern == FinishPattern::contour) {
        ContourParams c;
        c.z_step_mm = stepdown_of(job);
        c.tolerance_mm = job.tolerance_mm;
        // Room for the fitted curves' chords inside the level (FitParams::chord_sag_mm).
        c.level_margin_mm = rim_margin_mm + 0.05 * job.tolerance_mm;
        passes = contour_passes(drop, boundary, c);
        if (region)
            passes = clip_passes(passes, *region);
    } else {
        RasterParams r;
        r.angle_deg = job.angle_deg;
        r.stepover_mm = job.stepover_mm;
        r.pattern = job.pattern == FinishPattern::oneway  ? RasterPattern::oneway
                    : job.pattern == FinishPattern::cross ? RasterPattern::cross
                                                          : RasterPattern::zigzag;
        r.climb = job.climb;
        r.profile = profile_params(job.tolerance_mm, step);
        r.profile.below_mm += raster_lift_to_profile * job.tolerance_mm;
        r.on_grid = true;
        r.progress = progress;
        if (job.pattern == FinishPattern::pencil) { // the creases first, then what they leave
            pencil = plan_pencil(relief, drop, job.rest, job.tolerance_mm, r.profile);
            stats.pencil_passes = pencil->creases;
            stats.pencil_remaining_cells = pencil->remaining.count();
            passes = std::move(pencil->passes);
            region = &pencil->remaining;
        }
        r.region = region;
        std::vector<Pass> lines =
            region ? rest_raster(drop, boundary, r, job.pattern, *region, rest_bridge_mm(job))
                   : raster_passes(drop, boundary, r);
        passes.insert(passes.end(), std::make_move_iterator(lines.begin()),
                      std::make_move_iterator(lines.end()));
        stats.line_spacing_mm = raster_line_spacing(relief, boundary, r);
        if (job.scallop_mm > 0 && !region && job.pattern != FinishPattern::cross) {
            // Steep and shallow: a cross pass where the slope across these
            // lines raises the cusp above scallop + tolerance (scallop.hpp).
            const RestRegion steep =
                RestRegion(relief.rows(), relief.cols(), relief.pixel(),
                           steep_cells(morph::cl_surface(relief, job.finish_tool), job.finish_tool,
                                       stats.line_spacing_mm, job.scallop_mm + job.tolerance_mm,
                                       job.angle_deg))
                    .grown(scallop_margin_mm(stats.line_spacing_mm, relief.pixel()));
            stats.steep_cells = steep.count();
            if (!steep.empty()) {
                RasterParams cross = r;
                cross.angle_deg = job.angle_deg + 90.0;
                cross.progress = {};
                // Pieces of one cross line go on over short gaps, like rest
                // pieces: on the grid for axis lines, else along the profile.
                const double turns = cross.angle_deg / 90.0;
                const bool axis = std::fabs(turns - std::round(turns)) < 1e-9;
                const RestRegion closed =
                    axis ? close_gaps(steep, static_cast<long>(std::round(turns)) % 2 == 0,
                                      rest_bridge_mm(job))
                         : steep;
                cross.region = &closed;
                std::vector<Pass> more = raster_passes(drop, boundary, cross);
                if (!axis)
                    more = bridge_gaps(std::move(more), drop, rest_bridge_mm(job), r.profile);
                more = order_nearest(std::move(more), job.pattern == FinishPattern::zigzag);
                passes.insert(passes.end(), std::make_move_iterator(more.begin()),
                              std::make_move_iterator(more.end()));
            }
        }
    }
    if (region) // a zigzag line may be cut either way; contours and one-way lines keep theirs
        passes = order_nearest(std::move(passes), job.pattern == FinishPattern::zigzag ||
                                                      job.pattern == FinishPattern::cross ||
                                                      job.pattern == FinishPattern::pencil);
    stats.timings.passes_s += seconds_since(clock);
    FitParams fit = fit_params(job.tolerance_mm);
    fit.arcs = job.arcs;
    if (job.pattern != FinishPattern::contour)
        ride_above(passes, raster_lift * job.tolerance_mm,
                   raster_lift_to_profile * job.tolerance_mm, fit);
    if (job.pattern == FinishPattern::contour) { // XY curves, verified against the drop-cutter
        fit.drop = &drop;
        fit.splines = job.arcs && job.splines;
    }
    Operation op{"finishing " + job.finish_tool.describe(),
                 operation_start(tool, job.finish_cutting.rpm)};
    if (job.scallop_mm > 0)
        op.path.comment(
            scallop_comment(job.scallop_mm, job.stepover_mm, stats.steep_cells, relief.size()));
    if (stats.line_spacing_mm > 0) // the machine grid is part of what was cut
        op.path.comment(grid_comment(relief.pixel(), stats.line_spacing_mm));
    std::vector<FittedPass> fitted = fit_all(passes, fit);
    // Rest pieces close to each other: on along the surface, not lifted over
    // (where the lines may be cut either way: contours and one-way lines keep
    // their direction of cut).
    if (region && (job.pattern == FinishPattern::zigzag || job.pattern == FinishPattern::cross ||
                   job.pattern == FinishPattern::pencil))
        fitted =
            join_on_surface(std::move(fitted), drop, rest_bridge_mm(job),
                            profile_params(job.tolerance_mm, step), raster_lift * job.tolerance_mm);
    stats.timings.fit_s += seconds_since(clock);
    LinkParams links = finish_link_params(job, relief);
    if (region || stats.steep_cells > 0) // many short links between pieces: straight where safe
        links.direct_max_mm = std::max(4.0 * job.stepover_mm, 4.0 * relief.pixel());
    link_passes(op.path, fitted, drop, links, &stats.links);
    stats.timings.links_s += seconds_since(clock);
    stats.passes += passes.size();
    return op;
}

} // namespace

double estimated_planning_bytes(double cells)
{
    return cells * 10.0 + 10e6;
}

double estimated_planning_bytes(int rows, int cols, double pixel_mm, const MillJob& job)
{
    const double cells = static_cast<double>(rows) * cols;
    double points = 0.0;
    if (job.pattern != FinishPattern::contour && job.stepover_mm > 0.0) {
        const double a = job.angle_deg * std::acos(-1.0) / 180.0;
        const double w = cols * pixel_mm, h = rows * pixel_mm;
        const double across = std::fabs(w * std::sin(a)) + std::fabs(h * std::cos(a));
        const double along = std::fabs(w * std::cos(a)) + std::fabs(h * std::sin(a));
        const double px = pixel_mm;
        points = (across / job.stepover_mm + 1.0) * (along / px + 1.0);
        if (job.pattern == FinishPattern::cross)
            points += (along / job.stepover_mm + 1.0) * (across / px + 1.0);
    }
    const double per_point = [&] {
        switch (job.finish_tool.shape()) {
        case tool::Shape::ball:
            return 50.0;
        case tool::Shape::bull:
            return 60.0;
        case tool::Shape::tapered_ball:
            return 200.0;
        case tool::Shape::flat:
            return 500.0;
        case tool::Shape::vbit:
            return 1500.0;
        }
        return 1500.0;
    }();
    return estimated_planning_bytes(cells) + per_point * points;
}

MillPlan plan_mill(const HeightField& relief_z, const MillJob& job, const Progress& progress)
{
    validate_mill_job(job);
    require_fits(job.finish_tool, relief_z, "finish tool");
    if (job.rough_tool)
        require_fits(*job.rough_tool, relief_z, "rough tool");
    MillPlan plan;
    plan.stats.grid_mm = relief_z.pixel();
    Program& program = plan.program;
    program.name = job.name;
    program.safe_z_mm = job.safe_z_mm;
    const double depth =
        job.stock_depth_mm > 0
            ? job.stock_depth_mm
            : std::max(1e-3, -static_cast<double>(*std::min_element(relief_z.heights().begin(),
                                                                    relief_z.heights().end())));
    program.stock = {relief_z.width_mm(), relief_z.height_mm(), depth};
    const Boundary boundary(relief_z, job.boundary);
    int tool = 1;
    if (job.rough_tool) {
        progress.update("mill: roughing", 0.0);
        program.tools.push_back(
            {1, job.rough_description.empty() ? job.rough_tool->spec() : job.rough_description,
             job.rough_tool->diameter()});
        auto clock = std::chrono::steady_clock::now();
        program.operations.push_back(roughing(relief_z, job, boundary, plan.stats));
        plan.stats.timings.roughing_s = seconds_since(clock);
        tool = 2;
    }
    std::optional<RestRegion> region;
    if (job.rest.enabled) {
        progress.update("mill: rest region", 0.0);
        auto clock = std::chrono::steady_clock::now();
        region = rest_region_for(relief_z, job.finish_tool, job.rest, job.tolerance_mm);
        plan.stats.rest_cells = region->count();
        plan.stats.timings.rest_s = seconds_since(clock);
    }
    if (!region && job.region) {
        region = *job.region;
        plan.stats.rest_cells = region->count();
    }
    progress.update("mill: finishing", job.rough_tool ? 0.5 : 0.0);
    program.tools.push_back(
        {tool, job.finish_description.empty() ? job.finish_tool.spec() : job.finish_description,
         job.finish_tool.diameter()});
    program.operations.push_back(finishing(relief_z, job, boundary, tool, plan.stats,
                                           progress.part(job.rough_tool ? 0.5 : 0.0, 0.9),
                                           region ? &*region : nullptr));
    progress.done("mill: finishing");
    auto clock = std::chrono::steady_clock::now();
    for (const Operation& op : program.operations)
        measure_toolpath(op.path, plan.stats);
    if (region)
        plan.stats.rest_use = use_inside(program.operations.back().path, *region);
    plan.stats.timings.estimate_s = seconds_since(clock);
    if (plan.stats.cut_length_mm <= 0 && !job.rest.enabled && !job.region)
        throw JobError("mill: nothing to cut inside the boundary");
    return plan;
}

void measure_toolpath(const Toolpath& path, MillStats& stats)
{
    Vec3 at{0, 0, 0};
    bool known = false;
    for (const Move& m : path.moves) {
        const Vec3* moved_to = motion_end(m);
        if (!moved_to)
            continue;
        double len = 0.0;
        if (const auto* a = std::get_if<Arc>(&m))
            len = known ? path_length(curve(at, *a)) : 0.0;
        else if (const auto* s = std::get_if<Spline>(&m))
            len = known ? path_length(curve(at, *s)) : 0.0;
        else if (known)
            len = distance(at, *moved_to);
        ++stats.moves;
        (std::holds_alternative<Rapid>(m) ? stats.rapid_length_mm : stats.cut_length_mm) += len;
        at = *moved_to;
        known = true;
    }
}

} // namespace basso::toolpath
