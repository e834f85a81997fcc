#include "job_plan.hpp"

#include "common.hpp"
#include "mill_support.hpp"

#include "basso/core/error.hpp"
#include "basso/gcode/writer.hpp"
#include "basso/sim/time_estimate.hpp"

#include <functional>
#include <map>

namespace basso::cli {

namespace {

/// The roughing operation planned with finishing operation k, if any.
const JobOperation* rough_before(const JobSpec& spec, std::size_t k)
{
    return k > 0 && spec.operations[k - 1].kind == OperationKind::roughing ? &spec.operations[k - 1]
                                                                           : nullptr;
}

/// plan_mill names its settings; a job names its keys.
[[noreturn]] void rethrow_for_job(const InputError& e, const JobSpec& spec, std::size_t k)
{
    const std::string setting = job_key(e.source(), spec, k);
    const std::string key = setting.empty() ? spec.operations[k].key : setting;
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
    op.name = job_op.label();
    toolpath::MillStats stats;
    toolpath::measure_toolpath(op.path, stats); // seconds: complete_programs, from the G-code
    planned.stats.push_back(stats);
    planned.tool_numbers.push_back(number);
    program.operations.push_back(std::move(op));
}

/// Each operation appended since the last call alone, written and parsed
/// back (what the estimate and the simulator read), with its time estimate:
/// the operations side by side, one per thread (each is a serial writer and
/// parser; the 1600-px plaque job's two finishings took 0.05 s each).
void complete_programs(PlannedJob& planned, const JobSpec& spec)
{
    const std::size_t first = planned.operation_programs.size();
    const std::size_t count = planned.program.operations.size();
    planned.operation_programs.resize(count);
    std::vector<std::function<void()>> tasks;
    for (std::size_t n = first; n < count; ++n)
        tasks.push_back([&planned, &spec, n] {
            const auto files = gcode::write_gcode(single_operation(planned, n), spec.post);
            planned.operation_programs[n] = gcode::parse_program(
                files.front().text, spec.name + " operation " + std::to_string(n + 1));
            planned.stats[n].seconds =
                sim::estimate_time(planned.operation_programs[n], spec.post.machine).accelerated_s;
        });
    run_in_parallel(tasks, [](std::size_t) {});
}

} // namespace

toolpath::MillJob mill_job(const JobSpec& spec, std::size_t k, double thickness)
{
    const JobOperation& finish = spec.operations.at(k);
    const JobOperation* rough = rough_before(spec, k);
    toolpath::MillJob job;
    job.name = spec.name;
    job.finish_tool = finish.tool.cutter;
    job.stock_depth_mm = thickness;
    job.stepover_mm = finish.stepover_mm;
    job.scallop_mm = finish.scallop_mm;
    job.angle_deg = finish.angle_deg;
    job.pattern = finish.pattern;
    job.climb = finish.climb;
    job.tolerance_mm = spec.tolerance_mm;
    job.surface = spec.surface;
    job.finish_cutting = finish.cutting;
    job.safe_z_mm = spec.safe_z_mm;
    job.boundary = spec.boundary;
    job.arcs = spec.arcs;
    job.splines = spec.arcs && spec.post.splines.mode == gcode::SplineMode::g5;
    job.stepdown_mm = finish.stepdown_mm;
    if (finish.rest) { // the openings of the earlier finishing tools, until plan_job has the stock
        job.rest.enabled = true;
        for (std::size_t i = 0; i < k; ++i)
            if (spec.operations[i].kind == OperationKind::finishing)
                job.rest.from.push_back(spec.operations[i].tool.cutter);
        job.rest.min_mm = finish.rest_min_mm.value_or(-1.0);
        job.rest.margin_mm = finish.rest_margin_mm.value_or(-1.0);
    }
    if (rough) {
        job.rough_tool = rough->tool.cutter;
        job.rough_stepover_mm = rough->stepover_mm;
        job.rough_cutting = rough->cutting;
        job.allowance_mm = rough->allowance_mm;
        job.stepdown_mm = rough->stepdown_mm;
    }
    return job;
}

void require_plan_memory(const JobSpec& spec, std::size_t k, int rows, int cols, double pixel_mm,
                         const Progress& progress)
{
    const std::string key = spec.operations.at(k).key + ".stepover";
    const toolpath::MillJob job = mill_job(spec, k, 1.0);
    try {
        require_planning_memory({spec.max_memory_gb, progress.silent()}, rows, cols, pixel_mm, job,
                                key);
    } catch (const InputError& e) {
        throw InputError(spec.file.string(), "", "key '" + key + "': " + e.problem());
    }
}

std::string job_key(const std::string& setting, const JobSpec& spec, std::size_t k)
{
    const std::string& finish = spec.operations.at(k).key;
    const JobOperation* rough_op = rough_before(spec, k);
    const std::string& rough = rough_op ? rough_op->key : finish;
    const std::map<std::string, std::string, std::less<>> keys = {
        {"stepover", finish + ".stepover"},
        {"scallop", finish + ".scallop_mm"},
        {"finish tool", finish + ".tool"},
        {"angle", finish + ".angle_deg"},
        {"pattern", finish + ".strategy"},
        {"feed", finish + ".feed"},
        {"plunge", finish + ".plunge"},
        {"rpm", finish + ".rpm"},
        {"ramp", finish},
        {"stepdown", rough + ".stepdown_mm"},
        {"rough stepover", rough + ".stepover"},
        {"rough tool", rough + ".tool"},
        {"rough feed", rough + ".feed"},
        {"rough plunge", rough + ".plunge"},
        {"rough rpm", rough + ".rpm"},
        {"allowance", rough + ".allowance_mm"},
        {"tolerance", "tolerance_mm"},
        {"safe z", "safe_z_mm"},
        {"grid", "grid_mm"},
        {"boundary", "boundary.shape"},
        {"margin", "boundary.margin_mm"},
        {"rest", finish + ".rest"},
        {"rest min", finish + ".rest_min_mm"},
        {"rest margin", finish + ".rest_margin_mm"},
    };
    const auto found = keys.find(setting);
    return found != keys.end() ? found->second : "";
}

PlannedJob plan_job(const JobSpec& spec, const HeightField& relief_z, double thickness,
                    const Progress& progress, const StockBefore& stock_before,
                    const RegionFor& region_for)
{
    PlannedJob planned;
    planned.program.name = spec.name;
    planned.program.safe_z_mm = spec.safe_z_mm;
    planned.program.stock = {relief_z.width_mm(), relief_z.height_mm(), thickness};
    for (std::size_t k = 0; k < spec.operations.size(); ++k) {
        const JobOperation& op = spec.operations[k];
        if (op.kind == OperationKind::roughing)
            continue; // planned with the finishing operation that follows it
        const JobOperation* rough = rough_before(spec, k);
        toolpath::MillPlan plan;
        try {
            toolpath::MillJob job = mill_job(spec, k, thickness);
            if (op.rest && stock_before) { // roughing and earlier finishing as they really cut
                complete_programs(planned, spec);
                job.rest.left = stock_before(planned, k);
            }
            if (!op.coin_elements.empty() && region_for)
                job.region = region_for(k);
            plan = toolpath::plan_mill(relief_z, job, progress);
        } catch (const InputError& e) {
            rethrow_for_job(e, spec, k);
        }
        auto& ops = plan.program.operations;
        if (rough) {
            append(planned, spec, k - 1, std::move(ops.front()));
            planned.stats.back().grid_mm = plan.stats.grid_mm;
        }
        append(planned, spec, k, std::move(ops.back()));
        planned.stats.back().grid_mm = plan.stats.grid_mm;
        planned.stats.back().line_spacing_mm = plan.stats.line_spacing_mm; // the report says it
        planned.stats.back().rest_cells = plan.stats.rest_cells;
        planned.stats.back().rest_use = plan.stats.rest_use;
        planned.stats.back().pencil_passes = plan.stats.pencil_passes;
    }
    // The one estimate, per operation on the very program the simulation
    // reads (each operation alone, written and parsed back), so the job
    // report and the header agree with it.
    complete_programs(planned, spec);
    double seconds = 0.0;
    for (const toolpath::MillStats& stats : planned.stats)
        seconds += stats.seconds;
    planned.program.estimated_seconds = seconds;
    return planned;
}

toolpath::Program single_operation(const PlannedJob& planned, std::size_t k)
{
    const toolpath::Program& all = planned.program;
    toolpath::Program one; // without a copy of every other operation's moves
    one.name = all.name;
    one.stock = all.stock;
    one.safe_z_mm = all.safe_z_mm;
    one.operations = {all.operations[k]};
    const int number = planned.tool_numbers[k];
    for (const toolpath::Tool& t : all.tools)
        if (t.number == number)
            one.tools.push_back(t);
    one.estimated_seconds = -1.0;
    return one;
}

} // namespace basso::cli
