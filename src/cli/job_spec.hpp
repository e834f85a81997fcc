#pragma once
// A `basso run` job file, read and checked (README.md, "Job files"). Every
// value is validated here, before any work starts, so a typo fails in a
// second with the file, line and key, not after the relief is solved.
#include "relief_input.hpp"

#include "basso/design/coin.hpp"
#include "basso/gcode/post.hpp"
#include "basso/relief/compress.hpp"
#include "basso/tool/tool_library.hpp"
#include "basso/toolpath/boundary.hpp"
#include "basso/toolpath/plan.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace basso::cli {

enum class OperationKind { roughing, finishing };

/// One [[operation]]: which tool, how, with what cutting data.
struct JobOperation {
    std::string key; ///< "operation[1]" (1-based), for messages
    OperationKind kind = OperationKind::finishing;
    tool::ToolEntry tool{"", tool::Cutter::ball(1.0), 0.0, 0.0, 0.0, 0.0,
                         ""}; ///< resolved (library or SPEC)
    toolpath::FinishPattern pattern = toolpath::FinishPattern::zigzag;
    double angle_deg = 0.0;
    bool climb = true;
    double stepover_mm = 0.0;          ///< resolved (percent of the tool diameter allowed)
    double scallop_mm = 0.0;           ///< > 0: scallop_mm gave the stepover (toolpath/scallop.hpp)
    std::optional<double> stepdown_mm; ///< none: plan_mill's default (MillJob::stepdown_mm)
    double allowance_mm = toolpath::default_allowance_mm; ///< roughing
    toolpath::CuttingData cutting; ///< resolved (job, else tool library, else default)
    /// rest = true: only where the stock the earlier operations left stands
    /// more than rest_min_mm above what this tool can leave (toolpath/rest.hpp).
    bool rest = false;
    std::optional<double> rest_min_mm, rest_margin_mm; ///< none: the defaults
    /// elements ("lettering,beads"): only these [coin] elements, grown by the
    /// tool's radius (job_coin.hpp).
    std::vector<std::string> coin_elements;
    /// A readable name: "roughing flat-6", "finishing ball-3.175 at 90 deg".
    std::string label() const;
};

struct JobSpec {
    std::filesystem::path file;  ///< the job file as given
    std::string name;            ///< program name (default: the file's stem)
    ReliefInputOptions input;    ///< paths already resolved from the job's folder
    relief::ReliefParams relief; ///< depth_mm set
    /// relief.tool_aware: the relief is made for the last finishing
    /// operation's tool (design::tool_aware_relief). Default: on, off for a die.
    bool tool_aware = true;
    /// relief.compare_tools ("T1,T2,..."): tool advice in the report
    /// (tool_advice.hpp) at relief.compare_scallop_mm.
    std::vector<tool::ToolEntry> compare_tools;
    double compare_scallop_mm = 0.01;
    double depth_mm = 0.0;           ///< relief depth (mm)
    double stock_width_mm = 0.0;     ///< 0 = the relief's width
    double stock_height_mm = 0.0;    ///< 0 = the relief's height
    double stock_thickness_mm = 0.0; ///< 0 = depth + top + 3 mm
    double top_mm = 0.0;             ///< material above the relief's highest point
    toolpath::BoundaryParams boundary;
    bool die = false;
    /// [coin]: the relief is the portrait of a coin face composed around it
    /// (job_coin.hpp); the face is what is cut.
    std::optional<design::CoinSpec> coin;
    gcode::Post post; ///< loaded and checked
    double tolerance_mm = toolpath::default_tolerance_mm;
    double max_memory_gb = 0.0; ///< max_memory_gb (or --max-memory); 0: the machine's
    double max_gcode_mb = default_max_gcode_mb; ///< max_gcode_mb
    double safe_z_mm = toolpath::default_safe_z_mm;
    /// What the finishing rasters are exact for (key `surface`: "points" or "triangles").
    toolpath::Surface surface = toolpath::Surface::triangles;
    std::optional<double> grid_mm; ///< machine grid (default: the relief's)
    bool arcs = true;
    std::vector<JobOperation> operations;
    bool write_stl = true;
    double stl_base_mm = 2.0;
    int stl_max_cells = 160000;         ///< relief.stl is resampled down to this many cells
    std::optional<double> sim_pixel_mm; ///< simulation grid (default: the relief's)
};

/// Reads and checks a job file. Relative paths resolve from the job file's
/// folder. Throws InputError(job file, line, "key 'x.y': problem") for unknown
/// keys, wrong types, bad numbers, missing files and unknown tools, and for
/// every operation what toolpath::validate_mill_job refuses.
JobSpec load_job(const std::filesystem::path& file);

} // namespace basso::cli
