#include "job_outputs.hpp"

#include "common.hpp"
#include "job_coin.hpp"
#include "job_html.hpp"
#include "job_stl.hpp"
#include "mill_support.hpp"

#include "basso/core/json.hpp"
#include "basso/core/output_file.hpp"
#include "basso/io/depth_image.hpp"
#include "basso/io/exr.hpp"
#include "basso/io/png.hpp"
#include "basso/io/preview.hpp"
#include "basso/sim/report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

namespace basso::cli {

namespace fs = std::filesystem;

std::vector<std::string> write_job_outputs(const JobSpec& job, JobResult& r, const fs::path& folder,
                                           const Progress& progress)
{
    const auto start = std::chrono::steady_clock::now();
    // Every file is independent of the others: write them on all threads,
    // the costliest first so that the threads finish together (each write's
    // cost: CPU ms measured for the 1600-px plaque job). Each writes through
    // its own temporary file (OutputFile), so a failure leaves nothing
    // half-written.
    std::vector<std::string> names;
    std::vector<std::pair<int, std::function<void()>>> writes;
    auto add = [&](const std::string& name, int cost, std::function<void(const fs::path&)> write) {
        names.push_back(name);
        writes.emplace_back(cost,
                            [path = folder / name, write = std::move(write)] { write(path); });
    };
    add("relief.exr", 36, [&](const fs::path& p) { io::write_height_field(p, r.relief); });
    add("relief.png", 50, [&](const fs::path& p) {
        io::write_image_png(p, io::render_shaded(r.relief, relief_preview_options(r.relief)));
    });
    if (job.write_stl)
        add("relief.stl", 16, [&](const fs::path& p) {
            write_relief_stl(p, r.relief, job.stl_base_mm, job.stl_max_cells);
        });
    for (std::size_t i = 0; i < r.gcode.size(); ++i)
        add(r.gcode_names[i], 1,
            [&r, i](const fs::path& p) { write_text_file(p, r.gcode[i].text); });
    add("cut.exr", 43, [&](const fs::path& p) { io::write_exr(p, r.cut); });
    add("cut.png", 72, [&](const fs::path& p) {
        io::write_image_png(p, io::render_shaded(r.cut, relief_preview_options(r.relief_z)));
    });
    if (r.coin && job.die) // the coin the die strikes (job_coin.hpp)
        add("coin.png", 72, [&](const fs::path& p) { write_coin_png(p, r.cut, r.relief); });
    add("deviation.png", 29, [&](const fs::path& p) {
        io::write_rgb_png(p, r.deviation.gouge.cols(), r.deviation.gouge.rows(),
                          sim::heat_map_rgb(r.deviation));
    });
    add("toolpath.png", 68,
        [&](const fs::path& p) { write_toolpath_png(p.string(), r.relief_z, r.planned.program); });
    PageData page; // report.html's surfaces and paths (written last) meanwhile
    writes.emplace_back(65, [&] { page = job_page_data(job, r); });
    std::stable_sort(writes.begin(), writes.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<std::function<void()>> tasks;
    for (auto& write : writes)
        tasks.push_back(std::move(write.second));
    // On the cores alone, even on a busy machine (share_cores_with_load):
    // each write holds a whole image or file besides the job's grids, and
    // two more at once raised the 1600-px job's peak from 185 to 266 MB.
    const int threads = std::min(core_count(), thread_count());
    run_in_parallel(
        tasks,
        [&](std::size_t done) {
            progress.update("run: writing outputs", double(done) / double(tasks.size()));
        },
        threads);
    names.push_back("report.json");
    names.push_back("report.html");
    r.steps.push_back(
        {"write outputs",
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), threads});
    const std::string report = job_report_json(job, r, names);
    write_text_file(folder / "report.json", report);
    write_job_html(folder, job, report, names, page);
    progress.done("run: writing outputs");
    return names;
}

namespace {

std::string num(double value)
{
    return json_number(value, 6);
}

std::string quoted(const std::string& text)
{
    return json_string(text);
}

} // namespace

double rest_estimated_s(const OperationResult& op)
{
    // The operation's acceleration-aware estimate over its plain feed-rate
    // time, applied to the feed-rate time inside the region.
    const double plain = op.sim.time.total_s;
    return plain > 0 ? op.plan.rest_use.feed_s * op.plan.seconds / plain : 0.0;
}

namespace {

std::string deviation_json(const DeviationSummary& d)
{
    return "{\"max_gouge_mm\":" + num(d.max_gouge) +
           ",\"gouged_cells\":" + std::to_string(d.gouged_cells) +
           ",\"max_leftover_mm\":" + num(d.max_leftover) +
           ",\"mean_leftover_mm\":" + num(d.mean_leftover) +
           ",\"p95_leftover_mm\":" + num(d.p95_leftover) +
           ",\"leftover_cells\":" + std::to_string(d.leftover_cells) +
           ",\"cells_inside_boundary\":" + std::to_string(d.cells) + "}";
}

std::string files_json(const std::vector<std::string>& files)
{
    std::string out = "[";
    for (std::size_t i = 0; i < files.size(); ++i)
        out += (i ? "," : "") + quoted(files[i]);
    return out + "]";
}

void operations_json(std::ostringstream& o, const JobSpec& job, const JobResult& r)
{
    o << "\"operations\":[";
    for (std::size_t k = 0; k < r.operations.size(); ++k) {
        const JobOperation& op = job.operations[k];
        const OperationResult& res = r.operations[k];
        const sim::TimeEstimate& t = res.sim.time;
        o << (k ? "," : "") << "{\"name\":" << quoted(op.label()) << ",\"type\":\""
          << (op.kind == OperationKind::roughing ? "roughing" : "finishing")
          << "\",\"tool\":" << quoted(op.tool.name)
          << ",\"cutter\":" << quoted(op.tool.cutter.spec())
          << ",\"tool_number\":" << r.planned.tool_numbers[k]
          << ",\"files\":" << files_json(res.files) << ",\"moves\":" << res.plan.moves
          << ",\"stepover_mm\":" << num(op.stepover_mm) << ",\"grid_mm\":" << num(res.plan.grid_mm);
        if (res.plan.line_spacing_mm > 0) // raster: the spacing used, <= the stepover
            o << ",\"line_spacing_mm\":" << num(res.plan.line_spacing_mm);
        o << ",\"cut_length_mm\":" << num(res.plan.cut_length_mm)
          << ",\"rapid_length_mm\":" << num(res.plan.rapid_length_mm)
          << ",\"estimated_s\":" << num(res.plan.seconds);
        if (op.scallop_mm > 0)
            o << ",\"scallop_mm\":" << num(op.scallop_mm);
        if (op.rest)
            o << ",\"rest\":true,\"rest_cells\":" << res.plan.rest_cells
              << ",\"rest_region\":{\"cells\":" << res.plan.rest_cells
              << ",\"cut_mm\":" << num(res.plan.rest_use.cut_mm)
              << ",\"feed_s\":" << num(res.plan.rest_use.feed_s)
              << ",\"estimated_s\":" << num(rest_estimated_s(res)) << "}";
        if (op.pattern == toolpath::FinishPattern::pencil)
            o << ",\"pencil_creases\":" << res.plan.pencil_passes;
        o << ",\"simulated\":{\"feed_s\":" << num(t.feed_s) << ",\"rapid_s\":" << num(t.rapid_s)
          << ",\"total_s\":" << num(t.total_s) << ",\"accelerated_s\":" << num(t.accelerated_s)
          << ",\"removed_mm3\":" << num(res.sim.removed_mm3)
          << ",\"lowest_z_mm\":" << num(res.sim.lowest_z) << ",\"warnings\":" << res.warnings
          << "},\"after\":" << deviation_json(res.after) << "}";
    }
    o << "],";
}

/// {"shade_gain":..,"shade_fidelity":..} or null when the silhouette is too
/// small to measure.
std::string detail_json(const relief::DetailMeasure& d)
{
    if (!d.valid())
        return "null";
    std::ostringstream o;
    o << "{\"shade_gain\":" << num(d.shade_gain) << ",\"shade_fidelity\":" << num(d.shade_fidelity)
      << ",\"cells\":" << d.cells << "}";
    return o.str();
}

/// The cut's shade gain as a fraction of the relief's.
double detail_kept(const JobResult& r)
{
    return r.relief_detail.shade_gain > 0 ? r.cut_detail.shade_gain / r.relief_detail.shade_gain
                                          : 0.0;
}

} // namespace

std::string job_report_json(const JobSpec& job, const JobResult& r,
                            const std::vector<std::string>& outputs)
{
    std::ostringstream o;
    const HeightField& g = r.relief_z;
    o << "{\"job\":" << quoted(job.file.string()) << ",\"name\":" << quoted(job.name)
      << ",\"post\":" << quoted(job.post.name) << ",\"tolerance_mm\":" << num(job.tolerance_mm)
      << ",\"die\":" << (job.die ? "true" : "false") << ",\"relief\":{\"method\":\""
      << relief::method_name(job.relief.method) << "\",\"cols\":" << r.relief.cols()
      << ",\"rows\":" << r.relief.rows() << ",\"pixel_mm\":" << num(r.relief.pixel())
      << ",\"depth_mm\":" << num(r.relief.foreground_range().max)
      << ",\"tau\":" << num(r.relief_stats.tau)
      << ",\"solver_iterations\":" << r.relief_stats.solver_iterations << ",\"tool_aware\":";
    if (r.tool_aware_for.empty())
        o << "null";
    else
        o << "{\"tool\":" << quoted(r.tool_aware_for)
          << ",\"ordinary_unfollowed\":" << num(r.tool_aware.unfollowed_before)
          << ",\"fine_boost\":" << num(r.tool_aware.boost)
          << ",\"depth_mm\":" << num(r.relief.foreground_range().max) << "}";
    o << "},\"machine_grid\":{\"cols\":" << g.cols() << ",\"rows\":" << g.rows()
      << ",\"pixel_mm\":" << num(g.pixel()) << "},\"stock\":{\"width_mm\":" << num(r.stock.width)
      << ",\"height_mm\":" << num(r.stock.height) << ",\"thickness_mm\":" << num(r.stock.thickness)
      << ",\"sim_pixel_mm\":" << num(r.stock.pixel) << "},";
    operations_json(o, job, r);
    o << "\"gcode\":[";
    for (std::size_t i = 0; i < r.gcode.size(); ++i)
        o << (i ? "," : "") << "{\"file\":" << quoted(r.gcode_names[i])
          << ",\"bytes\":" << r.gcode[i].text.size() << ",\"lines\":" << r.gcode[i].lines << "}";
    double estimated = 0.0, simulated = 0.0, length = 0.0;
    for (const OperationResult& op : r.operations) {
        estimated += op.plan.seconds;
        simulated += op.sim.time.accelerated_s;
        length += op.plan.cut_length_mm;
    }
    o << "],\"deviation\":" << deviation_json(r.final_deviation)
      << ",\"detail\":{\"relief\":" << detail_json(r.relief_detail)
      << ",\"cut\":" << detail_json(r.cut_detail) << ",\"cut_keeps\":"
      << (r.relief_detail.valid() && r.cut_detail.valid() ? num(detail_kept(r)) : "null") << "}"
      << ",\"tool_advice\":" << advice_json(r.tool_advice)
      << ",\"coin\":" << (r.coin ? coin_report_json(r.coin_cuts) : "null")
      << ",\"total\":{\"estimated_s\":" << num(estimated)
      << ",\"simulated_accelerated_s\":" << num(simulated) << ",\"cut_length_mm\":" << num(length)
      << "},\"steps\":[";
    for (std::size_t i = 0; i < r.steps.size(); ++i)
        o << (i ? "," : "") << "{\"name\":" << quoted(r.steps[i].name)
          << ",\"seconds\":" << num(r.steps[i].seconds) << ",\"threads\":" << r.steps[i].threads
          << "}";
    o << "],\"peak_memory_mb\":" << num(std::round(peak_memory_mb()))
      << ",\"outputs\":" << files_json(outputs) << "}\n";
    return o.str();
}

void print_job_summary(const JobSpec& job, const JobResult& r, const fs::path& folder)
{
    std::printf("run %s: relief %d x %d cells of %.4g mm (%.1f x %.1f mm, %.3g mm deep), "
                "post %s\n",
                job.name.c_str(), r.relief.cols(), r.relief.rows(), r.relief.pixel(),
                r.relief.width_mm(), r.relief.height_mm(), r.relief.foreground_range().max,
                job.post.name.c_str());
    if (!r.tool_aware_for.empty())
        std::printf("  relief made for %s: the ordinary relief's cut would miss %.1f %% of it by "
                    "more than %.3g mm; this one it can cut whole (relief.tool_aware = false: "
                    "the ordinary relief)\n",
                    r.tool_aware_for.c_str(), 100.0 * r.tool_aware.unfollowed_before,
                    job.tolerance_mm);
    for (std::size_t k = 0; k < r.operations.size(); ++k) {
        const OperationResult& op = r.operations[k];
        std::size_t bytes = 0;
        for (std::size_t i = 0; i < r.gcode.size(); ++i)
            for (const std::string& f : op.files)
                bytes += f == r.gcode_names[i] ? r.gcode[i].text.size() : 0;
        std::printf("  %zu. %-34s T%d  est. %5.1f min (sim. %5.1f min), cut %.2f m, %s %.0f kB; "
                    "gouge %.4f mm, leftover max %.3f mean %.3f mm\n",
                    k + 1, job.operations[k].label().c_str(), r.planned.tool_numbers[k],
                    op.plan.seconds / 60.0, op.sim.time.accelerated_s / 60.0,
                    op.plan.cut_length_mm / 1000.0,
                    op.files.empty() ? "-" : op.files.front().c_str(),
                    static_cast<double>(bytes) / 1000.0, op.after.max_gouge, op.after.max_leftover,
                    op.after.mean_leftover);
        if (job.operations[k].rest)
            std::printf("     rest region %zu cells: cut %.2f m, est. %.1f min inside it\n",
                        op.plan.rest_cells, op.plan.rest_use.cut_mm / 1000.0,
                        rest_estimated_s(op) / 60.0);
    }
    const DeviationSummary& d = r.final_deviation;
    std::printf("  deviation: max gouge %.4f mm (%zu cells beyond %.3g mm), leftover max %.3f mm, "
                "%.1f %% of the cells inside the boundary keep more than %.3g mm\n",
                d.max_gouge, d.gouged_cells, job.tolerance_mm, d.max_leftover,
                d.cells ? 100.0 * double(d.leftover_cells) / double(d.cells) : 0.0,
                job.tolerance_mm);
    if (r.relief_detail.valid() && r.cut_detail.valid())
        std::printf("  detail: relief shade gain %.2f (linear relief 1), fidelity %.2f; cut shade "
                    "gain %.2f (%.0f %% of the relief's), fidelity %.2f\n",
                    r.relief_detail.shade_gain, r.relief_detail.shade_fidelity,
                    r.cut_detail.shade_gain, 100.0 * detail_kept(r), r.cut_detail.shade_fidelity);
    if (r.coin)
        std::printf("%s", coin_summary_text(r.coin_cuts).c_str());
    if (!r.tool_advice.empty())
        std::printf("  tools (zigzag finishing, scallop %.3g mm):\n%s", job.compare_scallop_mm,
                    advice_text(r.tool_advice, r.relief_detail).c_str());
    std::string steps;
    double total = 0.0;
    for (const StepTime& s : r.steps) {
        steps += (steps.empty() ? "" : ", ") + s.name + " " + format_seconds(s.seconds);
        total += s.seconds;
    }
    std::printf("  time: %s (%s), peak memory %.0f MB -> %s/\n", format_seconds(total).c_str(),
                steps.c_str(), peak_memory_mb(), folder.string().c_str());
}

} // namespace basso::cli
