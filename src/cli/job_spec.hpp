#pragma once
// A `basso run` job file, read and checked (README.md, "Job files"). Every
// value is validated here, before any work starts, so a typo fails in a
// second with the file, line and key, not after the relief is solved.
#include "relief_input.hpp"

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
    double stepover_mm = 0.0;  ///< resolved (percent of the tool diameter allowed)
    double stepdown_mm = 0.0;  ///< 0 = default (roughing 40 % D, contour stepover / 2)
    double allowance_mm = 0.2; ///< roughing
    double feed = 1000.0, plunge = 300.0, rpm = 18000.0; ///< mm/min, mm/min, rev/min
    /// A readable name: "roughing flat-6", "finishing ball-3.175 at 90 deg".
    std::string label() const;
};

struct JobSpec {
    std::filesystem::path file;      ///< the job file as given
    std::string name;                ///< program name (default: the file's stem)
    ReliefInputOptions input;        ///< paths already resolved from the job's folder
    relief::ReliefParams relief;     ///< depth_mm set
    double depth_mm = 0.0;           ///< relief depth (mm)
    double stock_width_mm = 0.0;     ///< 0 = the relief's width
    double stock_height_mm = 0.0;    ///< 0 = the relief's height
    double stock_thickness_mm = 0.0; ///< 0 = depth + top + 3 mm
    double top_mm = 0.0;             ///< material above the relief's highest point
    toolpath::BoundaryParams boundary;
    bool die = false;
    gcode::Post post; ///< loaded and checked
    double tolerance_mm = 0.01;
    double safe_z_mm = 5.0;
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
/// keys, wrong types, bad numbers, missing files and unknown tools.
JobSpec load_job(const std::filesystem::path& file);

} // namespace basso::cli
