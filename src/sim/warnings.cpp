#include "sim_internal.hpp"

#include <algorithm>
#include <cstdio>

namespace basso::sim {

namespace {

std::string millimetres(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3f mm", v);
    return buffer;
}

void add(SimResult& result, const SimOptions& options, WarningKind kind, int line, double depth,
         std::string message)
{
    const auto k = static_cast<std::size_t>(kind);
    if (result.stats.warning_counts[k]++ < static_cast<std::size_t>(options.max_listed_warnings))
        result.warnings.push_back({kind, line, depth, std::move(message)});
}

} // namespace

const char* warning_name(WarningKind kind)
{
    switch (kind) {
    case WarningKind::rapid_cut:
        return "rapid_cut";
    case WarningKind::below_stock:
        return "below_stock";
    case WarningKind::spindle_off:
        return "spindle_off";
    case WarningKind::tool_change:
        return "tool_change";
    case WarningKind::machine_move:
        return "machine_move";
    }
    return "unknown";
}

MotionMarks MotionMarks::merge(const std::vector<MotionMarks>& parts)
{
    MotionMarks all(parts.front().removed.size());
    for (const MotionMarks& part : parts)
        for (std::size_t i = 0; i < all.removed.size(); ++i)
            all.note(static_cast<int>(i), part.removed[i], part.below[i]);
    return all;
}

void collect_warnings(const gcode::Program& program, const tool::Cutter& cutter,
                      const MotionMarks& marks, const SimOptions& options, SimResult& result)
{
    const double threshold = options.cut_threshold;
    for (std::size_t i = 0; i < program.motions.size(); ++i) {
        const gcode::Motion& m = program.motions[i];
        const double removed = marks.removed[i], below = marks.below[i];
        if (removed > threshold && m.kind == gcode::MotionKind::rapid)
            add(result, options, WarningKind::rapid_cut, m.line, removed,
                "line " + std::to_string(m.line) + ": rapid move (G0) cuts material, " +
                    millimetres(removed) + " deep (a crash)");
        else if (removed > threshold && !m.spindle_on)
            add(result, options, WarningKind::spindle_off, m.line, removed,
                "line " + std::to_string(m.line) + ": cuts " + millimetres(removed) +
                    " of material with the spindle off");
        if (below > threshold)
            add(result, options, WarningKind::below_stock, m.line, below,
                "line " + std::to_string(m.line) + ": cuts " + millimetres(below) +
                    " below the stock bottom");
    }
    int tool = -1;
    // With a cutter for every tool (SimOptions::tools) a tool change is simulated.
    for (const gcode::Motion& m : program.motions) {
        if (!options.tools.empty())
            break;
        if (m.kind == gcode::MotionKind::rapid || m.kind == gcode::MotionKind::dwell)
            continue;
        if (tool >= 0 && m.tool != tool)
            add(result, options, WarningKind::tool_change, m.line, 0.0,
                "line " + std::to_string(m.line) + ": cuts with tool T" + std::to_string(m.tool) +
                    " after T" + std::to_string(tool) + "; every cut is simulated with " +
                    cutter.describe());
        tool = m.tool;
    }
    for (const int line : program.machine_moves)
        add(result, options, WarningKind::machine_move, line, 0.0,
            "line " + std::to_string(line) +
                ": G53/G28 machine-coordinate move simulated as a retract to the highest Z so far");
}

} // namespace basso::sim
