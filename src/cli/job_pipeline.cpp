#include "job_pipeline.hpp"

#include "common.hpp"
#include "job_coin.hpp"
#include "mill_support.hpp"
#include "rank_select.hpp"

#include "basso/core/error.hpp"
#include "basso/gcode/parser.hpp"
#include "basso/morph/resample.hpp"
#include "basso/toolpath/boundary.hpp"
#include "basso/toolpath/plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <span>

namespace basso::cli {

namespace {

/// Times the steps of a run for the summary ("where time goes"), and
/// sizes each step's threads to the machine's load as the step begins.
class StepClock {
public:
    explicit StepClock(std::vector<StepTime>& steps) : m_steps(steps) { share_cores_with_load(); }
    void lap(const std::string& name)
    {
        const auto now = std::chrono::steady_clock::now();
        m_steps.push_back(
            {name, std::chrono::duration<double>(now - m_start).count(), thread_count()});
        m_start = now;
        share_cores_with_load(); // about 0.1 ms, counted in the next step
    }

private:
    std::vector<StepTime>& m_steps;
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};

/// The input loader and the relief solver name command-line options; a job
/// names its keys.
[[noreturn]] void rethrow_for_job(const InputError& e, const JobSpec& job)
{
    static const std::map<std::string, std::string> keys = {{"view", "input.view"},
                                                            {"width", "input.width_px"},
                                                            {"pixel", "input.pixel_mm"},
                                                            {"--pixel", "input.pixel_mm"},
                                                            {"size", "relief.width_mm"},
                                                            {"--size-mm", "relief.width_mm"},
                                                            {"background", "input.background"},
                                                            {"depth", "relief.depth_mm"},
                                                            {"input", "input"}};
    const auto found = keys.find(e.source());
    if (found == keys.end())
        throw e;
    if (e.source() == "input") // the solver's complaints are about the input file
        throw InputError(job.input.path.string(), e.location(), e.problem());
    throw InputError(job.file.string(), "", "key '" + found->second + "': " + e.problem());
}

/// require_memory for a job: an InputError names the job file and `key`.
void require_job_memory(const JobSpec& job, const Progress& progress, double bytes,
                        const std::string& key, const std::string& what, double pixel_mm)
{
    try {
        require_memory({job.max_memory_gb, progress.silent()}, bytes, key, what, [&](double share) {
            return "cells of " + coarser_pixel(pixel_mm, share) + " mm or larger fit";
        });
    } catch (const InputError& e) {
        throw InputError(job.file.string(), "", "key '" + key + "': " + e.problem());
    }
}

/// Before the relief is made, from its size (rows x cols cells of pixel_mm):
/// the job's machine grid and its simulation, beside what is still held
/// then (the relief, its machine copy: 10 B a cell, and the grid), must fit
/// the memory, so that a job too big for the machine stops in a second,
/// not after its relief.
void check_later_steps(const JobSpec& job, const Progress& progress, double rows, double cols,
                       double pixel_mm)
{
    double grid_rows = rows, grid_cols = cols, grid_pixel = pixel_mm;
    if (job.grid_mm) { // morph::resample's size
        grid_pixel = *job.grid_mm;
        grid_rows = std::max(1.0, std::round(rows * pixel_mm / grid_pixel));
        grid_cols = std::max(1.0, std::round(cols * pixel_mm / grid_pixel));
    }
    const double grid_bytes = toolpath::estimated_planning_bytes(grid_rows * grid_cols);
    if (job.grid_mm)
        require_job_memory(job, progress, grid_bytes, "grid_mm",
                           "a machine grid of " + number_text(grid_pixel) + " mm cells (" +
                               cells_text(grid_cols, grid_rows) + ")",
                           grid_pixel);
    for (std::size_t k = 0; k < job.operations.size(); ++k)
        if (job.operations[k].kind == OperationKind::finishing)
            require_plan_memory(job, k, static_cast<int>(grid_rows), static_cast<int>(grid_cols),
                                grid_pixel, progress);
    sim::StockSpec stock{std::max(job.stock_width_mm, grid_cols * grid_pixel),
                         std::max(job.stock_height_mm, grid_rows * grid_pixel), 1.0,
                         job.sim_pixel_mm.value_or(grid_pixel)};
    // The target is the relief on the machine grid, as wide as the stock.
    const double target_cells =
        std::ceil(stock.width / grid_pixel) * std::ceil(stock.height / grid_pixel);
    try {
        sim::check_stock(stock, "output.sim_pixel_mm");
    } catch (const InputError& e) {
        throw InputError(job.file.string(), "", "key 'output.sim_pixel_mm': " + e.problem());
    }
    require_job_memory(job, progress,
                       sim::estimated_simulation_bytes(stock, target_cells) + 10.0 * rows * cols +
                           grid_bytes,
                       "output.sim_pixel_mm",
                       "simulating on " + cells_text(stock.cols(), stock.rows()), stock.pixel);
}

/// The tool of the job's last finishing operation, or nullptr.
const tool::ToolEntry* last_finishing_tool(const JobSpec& job)
{
    for (auto op = job.operations.rbegin(); op != job.operations.rend(); ++op)
        if (op->kind == OperationKind::finishing)
            return &op->tool;
    return nullptr;
}

HeightField make_relief(const JobSpec& job, const Progress& progress, JobResult& r)
{
    relief::ReliefStats& stats = r.relief_stats;
    HeightField& source = r.source;
    try {
        ReliefInputOptions input_options = job.input;
        input_options.memory = {job.max_memory_gb, progress.silent()};
        input_options.relief_bytes = [&job](double cells) {
            return relief::estimated_peak_bytes(cells, job.relief.method);
        };
        input_options.before_relief = [&](double rows, double cols, double pixel_mm) {
            check_later_steps(job, progress, rows, cols, pixel_mm);
        };
        HeightField input = load_relief_input(input_options, progress);
        if (!input.pixel_known())
            throw InputError(
                job.file.string(), "",
                "key 'relief.width_mm': " + job.input.path.string() +
                    " does not say its pixel size: give relief.width_mm or input.pixel_mm");
        const tool::ToolEntry* finish = job.tool_aware ? last_finishing_tool(job) : nullptr;
        HeightField relief;
        if (finish) {
            design::ToolAwareOptions options;
            options.tolerance_mm = job.tolerance_mm;
            relief = design::tool_aware_relief(input, job.relief, finish->cutter, options, progress,
                                               &r.tool_aware);
            stats = r.tool_aware.relief;
            r.tool_aware_for = finish->name;
        } else {
            relief = relief::compress(input, job.relief, progress, &stats);
        }
        source = std::move(input);
        source.set_pixel(relief.pixel());
        return relief;
    } catch (const InputError& e) {
        rethrow_for_job(e, job);
    }
}

/// The relief in machine Z on the machine grid, centred on a stock that may
/// be larger than the relief (padding is background: the relief's floor, or
/// the stock top for a die), lowered by the material above its top.
HeightField machine_relief(const JobSpec& job, const HeightField& relief)
{
    const HeightField grid = job.grid_mm ? morph::resample(relief, *job.grid_mm) : relief;
    const HeightField placed = place_relief(grid, job.die);
    const double pixel = placed.pixel();
    auto cells = [&](double stock_mm, int own, const char* key) {
        if (stock_mm <= 0)
            return own;
        const int n = static_cast<int>(std::lround(stock_mm / pixel));
        if (n < own)
            throw InputError(job.file.string(), "",
                             std::string("key '") + key +
                                 "': the stock is smaller than the relief (" +
                                 std::to_string(own * pixel) + " mm)");
        return n;
    };
    const int cols = cells(job.stock_width_mm, placed.cols(), "stock.width_mm");
    const int rows = cells(job.stock_height_mm, placed.rows(), "stock.height_mm");
    const float floor = job.die ? 0.0f : static_cast<float>(-job.depth_mm);
    HeightField out(rows, cols, pixel, floor);
    out.set_pixel_known(true);
    const int r0 = (rows - placed.rows()) / 2, c0 = (cols - placed.cols()) / 2;
#pragma omp parallel for schedule(static)
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int pr = r - r0, pc = c - c0;
            const bool inside = pr >= 0 && pc >= 0 && pr < placed.rows() && pc < placed.cols();
            const float z = inside ? placed.at(pr, pc) : floor;
            out.at(r, c) = static_cast<float>(z - job.top_mm);
            out.set_foreground(r, c, inside && placed.foreground(pr, pc));
        }
    return out;
}

DeviationSummary summarize(const sim::Deviation& d, const toolpath::Boundary& boundary)
{
    DeviationSummary s;
    s.max_gouge = d.max_gouge;
    s.gouged_cells = d.gouged_cells;
    // Rows on every thread, each row's cells inside the boundary gathered at
    // the row's start; the sums per row added in row order.
    const HeightField& left = d.leftover;
    const int rows = left.rows(), cols = left.cols();
    std::vector<float> inside(left.size());
    std::vector<std::size_t> row_cells(static_cast<std::size_t>(rows));
    std::vector<double> row_sum(static_cast<std::size_t>(rows));
    double max_leftover = 0.0;
    std::size_t leftover_cells = 0;
#pragma omp parallel for schedule(static) reduction(max : max_leftover) reduction(+ : leftover_cells)
    for (int r = 0; r < rows; ++r) {
        float* out = inside.data() + left.index(r, 0);
        std::size_t n = 0;
        double sum = 0.0;
        for (int c = 0; c < cols; ++c) {
            if (!boundary.inside(left.x_of(c), left.y_of(r)))
                continue;
            const float value = left.at(r, c);
            out[n++] = value;
            sum += value;
            max_leftover = std::max(max_leftover, static_cast<double>(value));
            leftover_cells += value > d.tolerance ? 1 : 0;
        }
        row_cells[static_cast<std::size_t>(r)] = n;
        row_sum[static_cast<std::size_t>(r)] = sum;
    }
    double sum = 0.0;
    std::size_t cells = 0;
    std::vector<std::span<const float>> row_values(static_cast<std::size_t>(rows));
    for (int r = 0; r < rows; ++r) {
        const std::size_t n = row_cells[static_cast<std::size_t>(r)];
        row_values[static_cast<std::size_t>(r)] = {inside.data() + left.index(r, 0), n};
        cells += n;
        sum += row_sum[static_cast<std::size_t>(r)];
    }
    s.cells = cells;
    s.max_leftover = max_leftover;
    s.leftover_cells = leftover_cells;
    s.mean_leftover = s.cells ? sum / static_cast<double>(s.cells) : 0.0;
    if (cells > 0)
        s.p95_leftover = value_at_rank(
            row_values, static_cast<std::size_t>(0.95 * static_cast<double>(cells - 1)));
    return s;
}

std::vector<std::string> files_of(const JobResult& r, int tool)
{
    if (r.gcode.size() == 1)
        return r.gcode_names;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < r.gcode.size(); ++i)
        if (r.gcode[i].tool == tool)
            names.push_back(r.gcode_names[i]);
    return names;
}

/// Simulates the operations in order, each on the stock the previous one
/// left, as far as asked: a rest operation needs the stock before it while
/// the job is still being planned.
class Simulation {
public:
    Simulation(const JobSpec& job, JobResult& r, const Progress& progress)
        : m_job(job), m_r(r), m_progress(progress), m_boundary(r.relief_z, job.boundary)
    {
        m_options.time = job.post.machine; // the post's [machine], the job's [machine] over it
    }

    /// Simulates operations [done, end) of `programs`.
    void run_to(const std::vector<gcode::Program>& programs, std::size_t end)
    {
        for (; m_done < end; ++m_done) {
            const std::size_t k = m_done;
            const gcode::Program& program = programs.at(k);
            m_options.start = k > 0 ? &m_r.cut : nullptr;
            const tool::Cutter& cutter = m_job.operations[k].tool.cutter;
            sim::SimResult result =
                sim::simulate(program, cutter, m_r.stock, m_options, m_progress);
            m_r.deviation =
                sim::compare_with_target(result, program, m_r.relief_z, m_job.tolerance_mm);
            if (m_r.operations.size() <= k)
                m_r.operations.resize(k + 1);
            OperationResult& op = m_r.operations[k];
            op.sim = result.stats;
            op.warnings = result.warnings.size();
            op.after = summarize(m_r.deviation, m_boundary);
            m_r.cut = std::move(result.cut);
        }
    }

    /// The stock after the operations simulated so far, on relief_z's grid
    /// (each relief cell takes the stock cell under its centre).
    std::shared_ptr<const HeightField> stock_on_relief_grid() const
    {
        const HeightField& grid = m_r.relief_z;
        auto out = std::make_shared<HeightField>(grid.rows(), grid.cols(), grid.pixel(), 0.0f);
        const HeightField& cut = m_r.cut;
        if (m_done == 0) // the untouched stock top
            return out;
#pragma omp parallel for schedule(static)
        for (int r = 0; r < grid.rows(); ++r)
            for (int c = 0; c < grid.cols(); ++c) {
                const int sc =
                    std::clamp(static_cast<int>(grid.x_of(c) / cut.pixel()), 0, cut.cols() - 1);
                const int sj =
                    std::clamp(static_cast<int>(grid.y_of(r) / cut.pixel()), 0, cut.rows() - 1);
                out->at(r, c) = cut.at(cut.rows() - 1 - sj, sc);
            }
        return out;
    }

private:
    const JobSpec& m_job;
    JobResult& m_r;
    const Progress& m_progress;
    const toolpath::Boundary m_boundary;
    sim::SimOptions m_options;
    std::size_t m_done = 0;
};

} // namespace

JobResult compute_job(const JobSpec& job, const Progress& progress)
{
    JobResult r;
    StepClock clock(r.steps);
    progress.update("run: relief", 0.0);
    r.relief = make_relief(job, progress, r);
    clock.lap("relief");
    if (job.coin) {
        r.coin = compose_job_coin(*job.coin, r.relief, job.file);
        r.relief = r.coin->heights;
        r.source = r.relief;
        clock.lap("coin face");
    }
    r.relief_z = machine_relief(job, r.relief);
    const double thickness =
        job.stock_thickness_mm > 0 ? job.stock_thickness_mm : job.depth_mm + job.top_mm + 3.0;
    r.stock = {r.relief_z.width_mm(), r.relief_z.height_mm(), thickness,
               job.sim_pixel_mm.value_or(r.relief_z.pixel())};
    sim::check_stock(r.stock, "output.sim_pixel_mm"); // its memory: check_later_steps
    progress.update("run: toolpaths", 0.0);
    Simulation simulation(job, r, progress);
    r.planned = plan_job(
        job, r.relief_z, thickness, progress,
        [&](const PlannedJob& planned, std::size_t k) {
            simulation.run_to(planned.operation_programs, k);
            return simulation.stock_on_relief_grid();
        },
        [&](std::size_t k) {
            const JobOperation& op = job.operations[k];
            return coin_region(*r.coin, op.coin_elements, op.tool.cutter, r.relief_z, job.die);
        });
    clock.lap("toolpaths");
    r.gcode = gcode::write_gcode(r.planned.program, job.post);
    double bytes = 0.0;
    for (const auto& file : r.gcode)
        bytes += static_cast<double>(file.text.size());
    try {
        check_program_size(bytes, job.max_gcode_mb, "max_gcode_mb",
                           "tolerance_mm " + number_text(job.tolerance_mm) +
                               " and the operations' stepovers",
                           progress.silent());
    } catch (const InputError& e) {
        throw InputError(job.file.string(), "", "key 'max_gcode_mb': " + e.problem());
    }
    for (const auto& path : gcode::gcode_file_paths(job.name + "." + job.post.extension, r.gcode))
        r.gcode_names.push_back(path.filename().string());
    r.operations.resize(r.planned.program.operations.size()); // keeps what a rest step simulated
    for (std::size_t k = 0; k < r.operations.size(); ++k) {
        r.operations[k].plan = r.planned.stats[k];
        r.operations[k].files = files_of(r, r.planned.tool_numbers[k]);
    }
    clock.lap("G-code");
    progress.update("run: simulation", 0.0);
    simulation.run_to(r.planned.operation_programs, r.planned.operation_programs.size());
    r.final_deviation = r.operations.back().after;
    if (r.coin)
        r.coin_cuts =
            coin_element_cuts(*r.coin, r.deviation.leftover, r.relief_z, job.die, job.tolerance_mm);
    clock.lap("simulation");
    // The source placed as the relief is (mirrored for a die), its heights
    // rescaled by the measure itself.
    const HeightField source_z = machine_relief(job, r.source);
    const std::shared_ptr<const HeightField> cut_z = simulation.stock_on_relief_grid();
    // The two measures side by side, one a thread (each on a grid of about
    // 640 px, whose many short parallel loops gain little): without their
    // barriers, a thread a busy machine takes away holds up only its own.
    run_in_parallel({[&] { r.relief_detail = relief::measure_detail(r.relief_z, source_z); },
                     [&] { r.cut_detail = relief::measure_detail(*cut_z, source_z); }},
                    [](std::size_t) {});
    clock.lap("detail measure");
    if (!job.compare_tools.empty()) {
        progress.update("run: tool advice", 0.0);
        AdviceSettings settings;
        settings.scallop_mm = job.compare_scallop_mm;
        settings.tolerance_mm = job.tolerance_mm;
        r.tool_advice = advise_tools(r.relief, r.source, relief::measure_detail(r.relief, r.source),
                                     job.compare_tools, settings, job.post);
        progress.done("run: tool advice");
        clock.lap("tool advice");
    }
    return r;
}

} // namespace basso::cli
