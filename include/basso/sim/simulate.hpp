#pragma once
/// The G-code simulator: sweeps every motion of a program with the exact
/// shape of the tool over a z-map of the stock.
#include "basso/core/height_field.hpp"
#include "basso/core/progress.hpp"
#include "basso/gcode/parser.hpp"
#include "basso/sim/stock.hpp"
#include "basso/sim/time_estimate.hpp"
#include "basso/tool/cutter.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace basso::sim {

struct SimOptions {
    /// mm: chord error when arcs and splines are split. 0.2 um, so that steep
    /// walls (where an XY error shows several times larger in Z) stay within 1 um.
    double arc_tolerance = 0.0002;
    double cut_threshold = 0.001; ///< mm: removal deeper than this counts as cutting (warnings)
    TimeOptions time;
    int max_listed_warnings = 50; ///< per kind; the rest are counted
    /// The stock surface to start from (e.g. the cut a previous operation left,
    /// same grid as the stock map); nullptr = a fresh stock. Warnings then see
    /// the material that is really there, and removed_mm3 counts only what
    /// this program removes.
    const HeightField* start = nullptr;
    /// Sweep every segment over its whole footprint. By default a segment of a
    /// chain (its start is the previous segment's end) sweeps only the cells
    /// its neighbours do not already cut as low (Sweeper::needed_row), which
    /// gives the same surface; and only the cells within the segment's reach
    /// of the highest material (Sweeper::reach: a tapered ball 3 mm deep
    /// touches the stock with a fraction of its shank's disc). With this, every
    /// segment sweeps its tool's whole disc: the brute-force reference of the tests.
    bool whole_footprints = false;
    /// Cutters by tool number (Motion::tool): each motion is swept with the
    /// cutter of the tool in the spindle, a tool change switching the cutter
    /// between two motions. A motion whose tool is not here is swept with
    /// simulate()'s `cutter`. Empty: every motion is swept with `cutter`, and
    /// a cut with another tool number is a tool_change warning.
    std::map<int, tool::Cutter> tools;
    /// Program coordinates (mm) of the stock's lower-left top corner: the
    /// stock is not at X0 Y0 Z0 (a program centred on X0 Y0). The cut map's
    /// heights stay relative to the stock's top.
    Vec3 stock_origin;
};

enum class WarningKind {
    rapid_cut,   ///< a G0 removes material: a crash on a real machine
    below_stock, ///< the tool goes below the stock bottom where there is stock
    spindle_off, ///< a feed move removes material with the spindle stopped
    tool_change, ///< the program changes tools; one tool is simulated
    machine_move ///< G53/G28 approximated as a retract
};

struct SimWarning {
    WarningKind kind = WarningKind::rapid_cut;
    int line = 0;       ///< program line (0: the whole program)
    double depth = 0.0; ///< mm of material removed / below the bottom
    std::string message;
};

/// Short name of a warning kind ("rapid_cut", ...), for reports.
const char* warning_name(WarningKind kind);

/// What one tool did (SimOptions::tools given), in the order the tools first cut.
struct ToolStats {
    int tool = 0;             ///< tool number
    std::string cutter;       ///< its cutter's SPEC
    std::size_t motions = 0;  ///< motions made with it
    double feed_mm = 0.0;     ///< path length of its feed, arc and spline moves
    double feed_s = 0.0;      ///< their time at the programmed feed rate
    double removed_mm3 = 0.0; ///< material it removed
};

struct SimStats {
    TimeEstimate time;
    double removed_mm3 = 0.0; ///< material removed from the stock
    double lowest_z = 0.0;    ///< lowest tool tip Z of the program (mm)
    std::size_t motions = 0;
    std::size_t segments = 0; ///< straight pieces swept (arcs and splines split)
    std::size_t warning_counts[5] = {0, 0, 0, 0, 0}; ///< by WarningKind, all of them
    std::vector<ToolStats> tools; ///< per tool, when SimOptions::tools is not empty
};

struct SimResult {
    /// The cut surface: Z of the stock top per cell (0 uncut, >= -thickness).
    HeightField cut;
    /// Per cell, the index into program.motions of the motion that last
    /// lowered it, -1 if none (for gouge attribution).
    std::vector<std::int32_t> owner;
    SimStats stats;
    std::vector<SimWarning> warnings; ///< at most max_listed_warnings per kind
};

/// Simulates `program` cutting `stock` with `cutter` (or the cutters of
/// SimOptions::tools). The tool's tip is a motion's point less its
/// tool_length along Z; the stock sits at SimOptions::stock_origin. Uses every OpenMP
/// thread: the stock is split into bands of rows and each thread sweeps all
/// motions, in program order, over its bands, so warnings that depend on
/// the order (a rapid that cuts) are exact. Reports progress as "simulate".
/// Throws InputError("stock", ...) for a bad stock (check_stock) and
/// InputError("rapid rate" / "acceleration" / "junction deviation", ...) for
/// bad time options.
SimResult simulate(const gcode::Program& program, const tool::Cutter& cutter,
                   const StockSpec& stock, const SimOptions& options = {},
                   const Progress& progress = {});

} // namespace basso::sim
