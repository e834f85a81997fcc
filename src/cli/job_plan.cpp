#include "job_plan.hpp"

#include "mill_support.hpp"

#include "basso/core/error.hpp"
#include "basso/morph/resample.hpp"

#include <map>

namespace basso::cli {

namespace {

// plan_mill takes one set of cutting data for roughing and finishing; the
// job gives each operation its own. Plan with these marker values, then
// replace them per operation (every FeedRate is one or the other).
constexpr double marker_feed = 1000.0;
constexpr double marker_plunge = 300.0;
constexpr double marker_rpm = 18000.0;

toolpath::MillJob make_mill_job(const JobSpec& spec, const JobOperation& finish,
                                const JobOperation* rough, double thickness)
{
    toolpath::MillJob job;
    job.name = spec.name;
    job.finish_tool = finish.tool.cutter;
    job.stock_depth_mm = thickness;
    job.stepover_mm = finish.stepover_mm;
    job.angle_deg = finish.angle_deg;
    job.pattern = finish.pattern;
    job.climb = finish.climb;
    job.tolerance_mm = spec.tolerance_mm;
    job.feed_mm_min = marker_feed;
    job.plunge_mm_min = marker_plunge;
    job.rpm = marker_rpm;
    job.safe_z_mm = spec.safe_z_mm;
    job.boundary = spec.boundary;
    job.arcs = spec.arcs;
    job.splines = spec.arcs && spec.post.splines.mode == gcode::SplineMode::g5;
    job.stepdown_mm = finish.stepdown_mm > 0 ? finish.stepdown_mm : 0.5 * finish.stepover_mm;
    if (rough) {
        job.rough_tool = rough->tool.cutter;
        job.rough_stepover_mm = rough->stepover_mm;
        job.allowance_mm = rough->allowance_mm;
        job.stepdown_mm =
            rough->stepdown_mm > 0 ? rough->stepdown_mm : 0.4 * rough->tool.cutter.diameter();
    }
    return job;
}

void apply_cutting_data(toolpath::Toolpath& path, const JobOperation& op)
{
    for (toolpath::Move& m : path.moves) {
        if (auto* f = std::get_if<toolpath::FeedRate>(&m))
            f->mm_per_min = f->mm_per_min == marker_plunge ? op.plunge : op.feed;
        else if (auto* s = std::get_if<toolpath::SpindleChange>(&m); s && s->rpm == marker_rpm)
            s->rpm = op.rpm;
    }
}

/// plan_mill names command-line options; a job names its keys.
[[noreturn]] void rethrow_for_job(const InputError& e, const JobSpec& spec, const JobOperation& op)
{
    const std::map<std::string, std::string> keys = {{"--stepover", op.key + ".stepover"},
                                                     {"--stepdown", op.key + ".stepdown_mm"},
                                                     {"--angle", op.key + ".angle_deg"},
                                                     {"--tolerance", "tolerance_mm"},
                                                     {"--safe-z", "safe_z_mm"},
                                                     {"--boundary", "boundary.shape"},
                                                     {"--margin", "boundary.margin_mm"},
                                                     {"--pattern", op.key + ".strategy"}};
    const auto found = keys.find(e.source());
    const std::string key = found != keys.end() ? found->second : op.key;
    throw InputError(spec.file.string(), "", "key '" + key + "': " + e.problem());
}

std::string tool_description(const tool::ToolEntry& entry)
{
    const std::string spec = entry.cutter.spec();
    return entry.name == spec ? spec : entry.name + " (" + entry.cutter.describe() + ")";
}

/// Appends `op` to the program; a new tool gets the next T number, the same
/// tool as the previous operation keeps its own (no tool change).
void append(PlannedJob& planned, const JobSpec& spec, std::size_t k, toolpath::Operation op)
{
    const JobOperation& job_op = spec.operations[k];
    toolpath::Program& program = planned.program;
    const bool same_tool = k > 0 && spec.operations[k - 1].tool.name == job_op.tool.name;
    const int number =
        same_tool ? planned.tool_numbers.back() : static_cast<int>(program.tools.size()) + 1;
    if (!same_tool)
        program.tools.push_back(
            {number, tool_description(job_op.tool), job_op.tool.cutter.diameter()});
    auto& moves = op.path.moves;
    for (auto it = moves.begin(); it != moves.end(); ++it)
        if (auto* change = std::get_if<toolpath::ToolChange>(&*it)) {
            if (same_tool)
                moves.erase(it);
            else
                change->number = number;
            break;
        }
    apply_cutting_data(op.path, job_op);
    op.name = job_op.label();
    toolpath::MillStats stats;
    toolpath::measure_toolpath(op.path, stats); // seconds: plan_job, from the G-code
    planned.stats.push_back(stats);
    planned.tool_numbers.push_back(number);
    program.operations.push_back(std::move(op));
}

/// The grid a finishing operation is planned on: the relief's, or (unless
/// the job gives grid_mm) the finer one toolpath::machine_grid asks for so
/// that raster lines fall on cell centres at the stepover.
const HeightField& machine_grid_for(const JobSpec& spec, const JobOperation& op,
                                    const HeightField& relief_z, std::map<int, HeightField>& grids)
{
    if (spec.grid_mm || op.pattern == toolpath::FinishPattern::contour)
        return relief_z;
    const toolpath::MachineGrid mg =
        toolpath::machine_grid(relief_z.pixel(), relief_z.rows(), relief_z.cols(), op.stepover_mm);
    if (mg.refine <= 1)
        return relief_z;
    auto found = grids.find(mg.refine);
    if (found == grids.end())
        found = grids.emplace(mg.refine, morph::resample(relief_z, mg.pixel_mm)).first;
    return found->second;
}

} // namespace

PlannedJob plan_job(const JobSpec& spec, const HeightField& relief_z, double thickness,
                    const Progress& progress)
{
    PlannedJob planned;
    std::map<int, HeightField> grids; // refined machine grids, by refinement
    planned.program.name = spec.name;
    planned.program.safe_z_mm = spec.safe_z_mm;
    planned.program.stock = {relief_z.width_mm(), relief_z.height_mm(), thickness};
    for (std::size_t k = 0; k < spec.operations.size(); ++k) {
        const JobOperation& op = spec.operations[k];
        if (op.kind == OperationKind::roughing)
            continue; // planned with the finishing operation that follows it
        const JobOperation* rough = k > 0 && spec.operations[k - 1].kind == OperationKind::roughing
                                        ? &spec.operations[k - 1]
                                        : nullptr;
        toolpath::MillPlan plan;
        try {
            const HeightField& grid = machine_grid_for(spec, op, relief_z, grids);
            plan = toolpath::plan_mill(grid, make_mill_job(spec, op, rough, thickness), progress);
        } catch (const InputError& e) {
            rethrow_for_job(e, spec, op);
        }
        auto& ops = plan.program.operations;
        if (rough)
            append(planned, spec, k - 1, std::move(ops.front()));
        append(planned, spec, k, std::move(ops.back()));
    }
    // The one estimate, per operation on the very file the simulation reads
    // (single_operation), so the job report and the header agree with it.
    double seconds = 0.0;
    for (std::size_t k = 0; k < planned.stats.size(); ++k)
        seconds += planned.stats[k].seconds =
            estimate_seconds(single_operation(planned, k), spec.post);
    planned.program.estimated_seconds = seconds;
    return planned;
}

toolpath::Program single_operation(const PlannedJob& planned, std::size_t k)
{
    toolpath::Program one = planned.program;
    one.operations = {planned.program.operations[k]};
    const int number = planned.tool_numbers[k];
    one.tools.clear();
    for (const toolpath::Tool& t : planned.program.tools)
        if (t.number == number)
            one.tools.push_back(t);
    one.estimated_seconds = -1.0;
    return one;
}

} // namespace basso::cli
