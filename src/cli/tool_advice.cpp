#include "tool_advice.hpp"

#include "common.hpp"
#include "job_spec.hpp"
#include "mill_support.hpp"

#include "basso/core/error.hpp"
#include "basso/core/json.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/toolpath/plan.hpp"
#include "basso/toolpath/scallop.hpp"

#include <algorithm>
#include <cstdio>

namespace basso::cli {

namespace {

double stepover_for(const tool::ToolEntry& t, const AdviceSettings& settings)
{
    if (settings.stepover_mm)
        return std::min(*settings.stepover_mm, 2.0 * t.cutter.radius());
    if (t.cutter.shape() == tool::Shape::flat)
        throw InputError("compare tools", t.name + " is a flat end mill: it leaves no scallop "
                                                   "to size its stepover by; give a stepover");
    return toolpath::stepover_for_scallop(t.cutter, settings.scallop_mm);
}

// One zigzag finishing pass at 0 deg over the whole relief, timed as written.
void finishing_time(const HeightField& relief, const tool::ToolEntry& t, double stepover,
                    const AdviceSettings& settings, const gcode::Post& post, ToolAdvice& out)
{
    toolpath::MillJob job;
    job.name = "compare";
    job.finish_tool = t.cutter;
    job.stepover_mm = stepover;
    job.tolerance_mm = settings.tolerance_mm;
    job.surface = JobSpec().surface; // what basso run and basso mill plan on by default
    if (t.feed > 0)
        job.finish_cutting.feed_mm_min = t.feed;
    if (t.plunge > 0)
        job.finish_cutting.plunge_mm_min = t.plunge;
    if (t.rpm > 0)
        job.finish_cutting.rpm = t.rpm;
    const HeightField placed = place_relief(relief, false);
    const HeightField grid = to_machine_grid(placed, stepover, true, 0.0, true);
    const auto range = std::minmax_element(grid.heights().begin(), grid.heights().end());
    job.stock_depth_mm = std::max(1e-3, static_cast<double>(*range.second - *range.first));
    const toolpath::MillPlan plan = toolpath::plan_mill(grid, job);
    out.finishing_s = estimate_seconds(plan.program, post);
    out.cut_length_mm = plan.stats.cut_length_mm;
}

} // namespace

void check_advice(const std::vector<tool::ToolEntry>& tools, const AdviceSettings& settings)
{
    for (const tool::ToolEntry& t : tools)
        stepover_for(t, settings);
}

std::vector<ToolAdvice> advise_tools(const HeightField& relief, const HeightField& source,
                                     const relief::DetailMeasure& relief_detail,
                                     const std::vector<tool::ToolEntry>& tools,
                                     const AdviceSettings& settings, const gcode::Post& post)
{
    std::vector<ToolAdvice> out;
    for (const tool::ToolEntry& t : tools) {
        ToolAdvice a;
        a.tool = t.name;
        a.stepover_mm = stepover_for(t, settings);
        a.cut = relief::measure_detail(morph::opening(relief, t.cutter), source);
        a.kept = relief_detail.shade_gain > 0 ? a.cut.shade_gain / relief_detail.shade_gain : 0;
        finishing_time(relief, t, a.stepover_mm, settings, post, a);
        out.push_back(a);
    }
    return out;
}

std::string advice_text(const std::vector<ToolAdvice>& advice,
                        const relief::DetailMeasure& relief_detail)
{
    std::string text;
    char line[512];
    for (const ToolAdvice& a : advice) {
        if (a.cut.valid())
            std::snprintf(line, sizeof line,
                          "  %-22s cut keeps %3.0f %% of the shade gain (%.2f), fidelity %.2f of "
                          "%.2f; finishing %.1f min (lines %.3g mm apart, cut %.1f m)\n",
                          a.tool.c_str(), 100.0 * a.kept, a.cut.shade_gain, a.cut.shade_fidelity,
                          relief_detail.shade_fidelity, a.finishing_s / 60.0, a.stepover_mm,
                          a.cut_length_mm / 1000.0);
        else
            std::snprintf(line, sizeof line,
                          "  %-22s detail not measured (silhouette too small); finishing %.1f "
                          "min (lines %.3g mm apart, cut %.1f m)\n",
                          a.tool.c_str(), a.finishing_s / 60.0, a.stepover_mm,
                          a.cut_length_mm / 1000.0);
        text += line;
    }
    return text;
}

std::string advice_json(const std::vector<ToolAdvice>& advice)
{
    std::string out = "[";
    for (std::size_t i = 0; i < advice.size(); ++i) {
        const ToolAdvice& a = advice[i];
        out += (i ? "," : "") + std::string("{\"tool\":") + json_string(a.tool) +
               ",\"cut_shade_gain\":" + json_number(a.cut.shade_gain, 6) +
               ",\"cut_shade_fidelity\":" + json_number(a.cut.shade_fidelity, 6) +
               ",\"cut_keeps\":" + json_number(a.kept, 6) +
               ",\"stepover_mm\":" + json_number(a.stepover_mm, 6) +
               ",\"finishing_s\":" + json_number(a.finishing_s, 6) +
               ",\"cut_length_mm\":" + json_number(a.cut_length_mm, 6) + "}";
    }
    return out + "]";
}

} // namespace basso::cli
