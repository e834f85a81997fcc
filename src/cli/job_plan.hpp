#pragma once
// The operations of a job planned as one toolpath::Program: each finishing
// operation (with the roughing just before it) is one plan_mill call, the
// pieces are joined in order, tools numbered T1, T2, ... by tool change.
#include "job_spec.hpp"

#include "basso/core/height_field.hpp"
#include "basso/core/progress.hpp"
#include "basso/gcode/parser.hpp"
#include "basso/toolpath/plan.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace basso::cli {

struct PlannedJob {
    /// operations[k] is the job's operation k.
    toolpath::Program program;
    std::vector<int> tool_numbers;          ///< T number of each operation
    std::vector<toolpath::MillStats> stats; ///< per operation: moves, lengths, seconds
    /// Per operation: it alone (single_operation) written for the post and
    /// parsed back, what the time estimate and the simulator read.
    std::vector<gcode::Program> operation_programs;
};

/// The stock surface (machine Z, on relief_z's grid) the operations planned
/// so far leave before operation k: what a rest operation starts from.
using StockBefore =
    std::function<std::shared_ptr<const HeightField>(const PlannedJob& planned, std::size_t k)>;

/// The region a finishing operation k with coin elements cuts (job_coin.hpp).
using RegionFor = std::function<std::shared_ptr<const toolpath::RestRegion>(std::size_t k)>;

/// Plans every operation of `job` over `relief_z` (machine Z on the machine
/// grid). stock_thickness_mm goes into the program header. Throws
/// InputError(job file, ...) naming the operation's key for bad parameters,
/// JobError when there is nothing to cut. A rest operation starts from
/// stock_before (when given), else from its earlier finishing tools' openings.
PlannedJob plan_job(const JobSpec& job, const HeightField& relief_z, double stock_thickness_mm,
                    const Progress& progress, const StockBefore& stock_before = {},
                    const RegionFor& region_for = {});

/// The plan_mill job of finishing operation k of `job` (with the roughing
/// just before it, if any), its real feeds and speeds.
toolpath::MillJob mill_job(const JobSpec& job, std::size_t k, double stock_thickness_mm);

/// Planning finishing operation k of `spec` on a machine grid of rows x cols
/// cells of pixel_mm must fit the memory (toolpath::estimated_planning_bytes:
/// the stepover sets how many raster points are held). Throws InputError
/// naming the job file and the operation's stepover key.
void require_plan_memory(const JobSpec& spec, std::size_t k, int rows, int cols, double pixel_mm,
                         const Progress& progress);

/// The key of `job` that a setting plan_mill names (InputError::source) of
/// finishing operation k stands for: "operation[2].stepover", "tolerance_mm",
/// "boundary.margin_mm", ...; "" for a name that is not a setting.
std::string job_key(const std::string& setting, const JobSpec& job, std::size_t k);

/// A program with operation k of `planned` only (and its tool): what the
/// simulator runs for that operation.
toolpath::Program single_operation(const PlannedJob& planned, std::size_t k);

} // namespace basso::cli
