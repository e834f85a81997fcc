#pragma once
// The computing half of `basso run`: relief, machine grid, toolpaths, G-code
// text and the simulation of every operation in order. Nothing is written
// here; job_outputs writes the files.
#include "job_coin.hpp"
#include "job_plan.hpp"
#include "job_spec.hpp"
#include "tool_advice.hpp"

#include "basso/core/height_field.hpp"
#include "basso/core/progress.hpp"
#include "basso/design/coin.hpp"
#include "basso/design/tool_aware.hpp"
#include "basso/gcode/writer.hpp"
#include "basso/relief/compress.hpp"
#include "basso/relief/detail.hpp"
#include "basso/sim/deviation.hpp"
#include "basso/sim/simulate.hpp"

#include <optional>
#include <string>
#include <vector>

namespace basso::cli {

/// Gouge and leftover of a cut against the target (mm). Gouges count over
/// every cell; leftover only inside the boundary, where the job cuts.
struct DeviationSummary {
    double max_gouge = 0.0;
    std::size_t gouged_cells = 0; ///< gouge > tolerance
    double max_leftover = 0.0;
    double mean_leftover = 0.0;
    double p95_leftover = 0.0;      ///< 95 % of the cells inside the boundary have no more
    std::size_t leftover_cells = 0; ///< leftover > tolerance, inside the boundary
    std::size_t cells = 0;          ///< cells inside the boundary
};

struct OperationResult {
    toolpath::MillStats plan; ///< moves, path lengths, time estimate
    sim::SimStats sim;        ///< what the simulator measured
    std::size_t warnings = 0;
    DeviationSummary after;         ///< the cut after this operation
    std::vector<std::string> files; ///< G-code files that carry it
};

struct StepTime {
    std::string name;
    double seconds = 0.0;
    int threads = 1; ///< the threads the step had (share_cores_with_load)
};

struct JobResult {
    HeightField relief; ///< heights in mm (background 0) on the relief grid
    HeightField source; ///< the depth map the relief was made from, on the relief grid
    relief::ReliefStats relief_stats;
    HeightField relief_z; ///< machine Z on the machine grid (padded to the stock)
    sim::StockSpec stock;
    PlannedJob planned;
    std::vector<gcode::GcodeFile> gcode;
    std::vector<std::string> gcode_names; ///< file names (no folder)
    HeightField cut;                      ///< the stock after every operation
    sim::Deviation deviation;             ///< final cut against relief_z
    DeviationSummary final_deviation;
    std::vector<OperationResult> operations;
    std::vector<StepTime> steps;
    /// Fine detail (relief/detail.hpp) of the relief and of the final cut,
    /// both against the source, on the machine grid.
    relief::DetailMeasure relief_detail, cut_detail;
    /// relief.tool_aware: the tool the relief was made for ("" = an ordinary
    /// relief) and what design::tool_aware_relief did.
    std::string tool_aware_for;
    design::ToolAwareStats tool_aware;
    std::vector<ToolAdvice> tool_advice; ///< relief.compare_tools
    /// [coin]: the composed face (then also `relief` and `source`) and its
    /// element masks; `relief_stats` are the portrait's.
    std::optional<design::CoinFace> coin;
    std::vector<CoinElementCut> coin_cuts; ///< how much of each element the tools cut
};

/// Runs the whole job in memory. Throws InputError (naming the job file and
/// key where it can), JobError, NumericalError.
JobResult compute_job(const JobSpec& job, const Progress& progress);

} // namespace basso::cli
