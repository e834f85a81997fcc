#pragma once
/// plan_mill: a whole milling job (optional roughing, then finishing) as a
/// toolpath::Program. The relief comes already placed in machine Z
/// (ARCHITECTURE.md: highest point Z0, background at -depth) on the machine
/// grid; the stock is the grid's extent times `stock_depth_mm`.
#include "basso/core/height_field.hpp"
#include "basso/core/progress.hpp"
#include "basso/tool/cutter.hpp"
#include "basso/toolpath/boundary.hpp"
#include "basso/toolpath/cutting_data.hpp"
#include "basso/toolpath/fit.hpp"
#include "basso/toolpath/links.hpp"
#include "basso/toolpath/raster.hpp"
#include "basso/toolpath/rest.hpp"
#include "basso/toolpath/toolpath.hpp"

#include <optional>
#include <string>

namespace basso::toolpath {

/// pencil: rest finishing along the creases the earlier tools left
/// (pencil.hpp), then a zigzag at the job's angle over what those passes
/// leave (plan_pencil); needs MillJob::rest.
enum class FinishPattern { zigzag, oneway, cross, contour, pencil };
/// Parses zigzag | oneway | cross | contour | pencil; throws InputError("pattern", ...).
FinishPattern parse_pattern(const std::string& text);

/// Every setting of a milling job. Values marked "0:" or "< 0:" take the
/// default the comment gives.
struct MillJob {
    std::string name = "basso";
    tool::Cutter finish_tool = tool::Cutter::ball(3.175);
    std::string finish_description;         ///< "" = the cutter's SPEC
    std::optional<tool::Cutter> rough_tool; ///< flat or ball
    std::string rough_description;
    double stock_depth_mm = 0.0;    ///< 0: from the relief (-min Z)
    double stepover_mm = 0.3175;    ///< finishing; at most the finishing tool's diameter
    double rough_stepover_mm = 0.0; ///< 0: default_rough_stepover_percent of the roughing tool
    /// > 0: the stepover came from this scallop height (stepover_for_scallop,
    /// scallop.hpp); the program says so. Raster finishing (zigzag, oneway,
    /// not rest) then adds a pass at angle + 90 deg, clipped to the steep
    /// cells (steep_cells with an allowance of scallop + tolerance on the CL
    /// surface, grown by scallop_margin_mm). 0: the stepover was given.
    double scallop_mm = 0.0;
    /// Roughing layers; contour Z spacing. Not given: default_rough_stepdown_fraction
    /// of the roughing tool's diameter, else default_contour_stepdown_fraction
    /// of the stepover.
    std::optional<double> stepdown_mm;
    double allowance_mm =
        default_allowance_mm; ///< roughing leaves this above the relief (vertically)
    double angle_deg = 0.0;
    FinishPattern pattern = FinishPattern::zigzag;
    bool climb = true;
    double tolerance_mm = default_tolerance_mm;
    CuttingData finish_cutting; ///< feeds and rpm of the finishing operation
    CuttingData rough_cutting;  ///< feeds and rpm of the roughing operation
    double safe_z_mm = default_safe_z_mm;
    BoundaryParams boundary;
    bool arcs = true;     ///< fit arcs in the scan plane (XY for contours)
    bool splines = false; ///< contours: G5 splines too (the post must allow G5)
    /// Entry ramp after a retract, degrees from horizontal ([0, 90)); 0 =
    /// always plunge; < 0 = the default: 5 deg for roughing and for a flat
    /// or bull finishing tool, plunge for a ball, tapered ball or V-bit.
    double ramp_deg = -1.0;
    /// The surface the drop-cutters are exact for (DropCutter): the
    /// triangulated one relief.stl shows, or only its cell centres as points
    /// (faster, but between the centres the tool may then dip below the
    /// triangles, by far more than the tolerance at steps). Rasters only:
    /// the contour pattern plans on the points.
    Surface surface = Surface::triangles;
    /// Rest finishing (rest.hpp): the finishing operation cuts only where it
    /// can leave less than the earlier tools did; passes clipped to that
    /// region and ordered nearest-neighbour. Not with a roughing tool.
    RestSettings rest;
    /// Not null: the finishing cuts only these cells (on the relief's grid),
    /// clipped and ordered as a rest region is, e.g. a coin's lettering and
    /// beads grown by the tool's radius (design). Not with rest.
    std::shared_ptr<const RestRegion> region;
};

/// The stepdown plan_mill uses: job.stepdown_mm, or its default.
double stepdown_of(const MillJob& job);

/// Checks every setting of `job` that does not need the relief. Throws
/// InputError naming the setting in neutral words (a front end says them its
/// own way: `basso mill` "--stepover", a job file its key):
///   "stepover" (> 0, at most the finishing tool's diameter), "rough stepover"
///   (likewise for the roughing tool), "rough tool" (flat or ball), "stepdown",
///   "allowance", "tolerance", "feed" / "plunge" / "rpm" (finishing),
///   "rough feed" / "rough plunge" / "rough rpm", "safe z", "angle", "ramp",
///   "margin", "pattern" (pencil without rest), "rest" (with a roughing tool,
///   or without an earlier surface),
///   "rest min", "rest margin".
void validate_mill_job(const MillJob& job);

/// Wall-clock seconds per planning stage (for benchmarks; not part of the result).
struct MillTimings {
    double setup_s = 0.0;    ///< drop-cutter and boundary construction
    double passes_s = 0.0;   ///< finishing passes (raster profiles / contours)
    double fit_s = 0.0;      ///< fitting lines and arcs
    double links_s = 0.0;    ///< linking passes (stay-down checks)
    double roughing_s = 0.0; ///< the whole roughing operation
    double estimate_s = 0.0; ///< measuring the toolpath (measure_toolpath)
    double rest_s = 0.0;     ///< rest finishing: the rest region (openings, growing)
};

struct MillStats {
    std::size_t passes = 0;
    std::size_t moves = 0;      ///< Line / Arc / Spline / Rapid moves
    double cut_length_mm = 0.0; ///< feed moves
    double rapid_length_mm = 0.0;
    double seconds = 0.0;         ///< machining time: 0 from plan_mill; the caller sets it
                                  ///< from the one estimate (sim::estimate_time)
    double grid_mm = 0.0;         ///< the machine grid's pixel (the relief's as given)
    double line_spacing_mm = 0.0; ///< raster finishing: distance between lines (<= stepover)
    std::size_t rest_cells = 0;   ///< rest finishing: cells of the grown rest region
    /// Rest finishing: the feed path over the grown rest region, and its time
    /// at the programmed feed rates (use_inside, rest.hpp).
    RegionUse rest_use;
    /// Scallop finishing (MillJob::scallop_mm): cells of the grown steep region
    /// that got the cross pass (scallop.hpp steep_cells).
    std::size_t steep_cells = 0;
    std::size_t pencil_passes = 0; ///< pattern pencil: creases followed (PencilPlan::creases)
    std::size_t pencil_remaining_cells = 0; ///< pattern pencil: rest cells left to the zigzag
    MillTimings timings;
    LinkStats links;
};

struct MillPlan {
    Program program;
    MillStats stats;
};

/// The rule for a cutter with a flute length (tool::Cutter::flute_length > 0):
/// the relief, `depth_mm` deep, must not be deeper. Throws InputError(setting,
/// "the relief is D mm deep, deeper than the flute length F mm"); a front end
/// that lets the user cut anyway says how in its own words.
void require_flute_reach(const tool::Cutter& cutter, double depth_mm, const std::string& setting);

/// Plans the job. Throws InputError for invalid settings (validate_mill_job;
/// "boundary" / "margin" for a boundary that does not fit the stock, "finish
/// tool" / "rough tool" for a tool larger than the stock), JobError when
/// there is nothing to cut (a rest operation with an empty region is not an
/// error: its operation has no passes).
MillPlan plan_mill(const HeightField& relief_z, const MillJob& job,
                   const Progress& progress = Progress());

/// Peak memory (bytes) of planning on a machine grid of `cells` cells
/// (bench/memory_bench: 10 B a cell, the relief and its transposed copy,
/// plus the process's own ~10 MB), before the moves: a program's size is
/// held against max_gcode_mb once it is planned.
double estimated_planning_bytes(double cells);
/// The same for planning `job` on a relief of rows x cols cells, with
/// the raster finishing's points: a line every stepover across the relief,
/// a point every cell along it. What a point costs depends on how many moves
/// the fit keeps and the bisection adds, which depends on the tool (measured
/// with `basso mill` on the medallion relief at stepovers 0.1 and 0.05 mm,
/// bench/memory_bench): 50 B for a ball, 60 for a bull nose, 200 for a
/// tapered ball, 500 for a flat end mill (its staircase at walls) and
/// 1500 for a V-bit (its sharp tip follows every sample, 3.7 moves a
/// point). The program's size is then held against max_gcode_mb.
double estimated_planning_bytes(int rows, int cols, double pixel_mm, const MillJob& job);

/// Adds the toolpath's motions to stats.moves and their true path lengths
/// (helices with their Z travel, splines along the curve: core/linearize.hpp)
/// to stats.cut_length_mm / rapid_length_mm. The machining time is not
/// estimated here: the one estimator (sim::estimate_time) works on the
/// G-code as written, which the CLI parses back.
void measure_toolpath(const Toolpath& path, MillStats& stats);

/// Sampling and fitting bounds for `tolerance_mm`: below 10 % (split between
/// profile and fit), above the tolerance (likewise).
ProfileParams profile_params(double tolerance_mm, double step_mm);
FitParams fit_params(double tolerance_mm);

/// The machine grid `basso mill` (and `basso run`) plans on when no grid is
/// given (ARCHITECTURE.md): the relief's own, whatever the stepover. X and Y
/// raster lines lie on rows / columns of cell centres, line_cells cells
/// apart, when whole cells lose at most 10 % of the stepover
/// (grid_line_cells), else between the rows, evenly spread at most the
/// stepover apart (RasterParams::on_grid). Either way every path point is an
/// exact drop-cutter height (GridRaster) and planning costs the path's
/// length times the tool's footprint, never a finer grid.
struct MachineGrid {
    double pixel_mm = 0.0;     ///< machine grid cell size: the relief's pixel
    int refine = 1;            ///< always 1 (the grid is never refined nor coarsened)
    int line_cells = 0;        ///< lines on rows: every line_cells cells; 0: between rows
    double spacing_mm = 0.0;   ///< line_cells * pixel_mm, or (between rows) the stepover,
                               ///< an upper bound of the even spacing
    bool lines_on_grid = true; ///< lines on rows / columns of cell centres
};

/// The machine grid above for a relief of rows x cols cells of pixel_mm.
/// Throws InputError ("stepover") for a non-positive stepover,
/// InputError("grid") for a non-positive pixel.
MachineGrid machine_grid(double pixel_mm, int rows, int cols, double stepover_mm);

} // namespace basso::toolpath
