#include "simulation_html.hpp"

#include <algorithm>
#include <map>
#include <memory>

namespace basso::cli {

namespace {

/// Each tool's cutter as the simulator reported it ("T2 ball:3").
std::string tool_label(const sim::SimResult& r, int tool)
{
    for (const sim::ToolStats& t : r.stats.tools)
        if (t.tool == tool)
            return "T" + std::to_string(tool) + " " + t.cutter;
    return "T" + std::to_string(tool);
}

} // namespace

void add_simulation(const SimulationView& v, PageInput& page)
{
    const double base = v.origin.z - v.stock->thickness;
    // The cut's heights are below the stock top; the page wants program Z.
    auto cut = std::make_shared<HeightField>(v.result->cut);
    for (float& h : cut->heights())
        h += static_cast<float>(v.origin.z);
    page.surfaces.push_back({"cut", v.prefix + "Simulated cut", cut.get(), v.origin.x, v.origin.y,
                             false, nullptr, base});
    page.keep.push_back(cut);
    if (v.target && v.deviation) {
        auto as_cut = std::make_shared<HeightField>(*v.target);
        auto deviation = std::make_shared<HeightField>(*v.target);
        for (std::size_t i = 0; i < as_cut->size(); ++i) {
            const float d = v.deviation->leftover.heights()[i] - v.deviation->gouge.heights()[i];
            deviation->heights()[i] = d;
            as_cut->heights()[i] += d;
        }
        page.surfaces.push_back(
            {"relief", v.prefix + "Target", v.target, 0.0, 0.0, false, nullptr, base});
        page.surfaces.push_back({"deviation", v.prefix + "Deviation", as_cut.get(), 0.0, 0.0, false,
                                 deviation.get(), base});
        page.keep.push_back(as_cut);
        page.keep.push_back(deviation);
    }
    // One path set per tool that cuts (a T0 that only moves in rapids before
    // the first tool change is left out).
    std::vector<int> tools;
    for (const gcode::Motion& m : v.program->motions)
        if (m.kind != gcode::MotionKind::dwell && m.kind != gcode::MotionKind::rapid &&
            std::find(tools.begin(), tools.end(), m.tool) == tools.end())
            tools.push_back(m.tool);
    for (const int t : tools)
        page.paths.push_back({v.prefix + tool_label(*v.result, t), v.program, t});
}

} // namespace basso::cli
