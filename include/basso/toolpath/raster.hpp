#pragma once
/// Raster finishing: parallel straight passes at any angle, each a drop-cutter
/// profile (profile.hpp) clipped to the boundary.
#include "basso/core/progress.hpp"
#include "basso/toolpath/boundary.hpp"
#include "basso/toolpath/pass.hpp"
#include "basso/toolpath/profile.hpp"
#include "basso/toolpath/rest_region.hpp"

#include <string>
#include <vector>

namespace basso::toolpath {

enum class RasterPattern { zigzag, oneway, cross };

struct RasterParams {
    double angle_deg = 0.0;   ///< direction of the passes, from +X towards +Y
    double stepover_mm = 0.3; ///< distance between neighbouring passes (> 0)
    RasterPattern pattern = RasterPattern::zigzag;
    /// One-way passes: climb (true) or conventional milling for a clockwise
    /// (M3) spindle. Passes advance to the left of their direction
    /// (angle + 90 deg); climb cuts backwards so the uncut side is on the
    /// cutter's right.
    bool climb = true;
    ProfileParams profile;
    /// Angles that are multiples of 90 deg: profile the lines with GridRaster
    /// (exact, much faster), from the first to the last edge row (X) or
    /// column (Y) of the relief's cell centres. They lie on rows / columns of
    /// cell centres k = grid_line_cells(pixel, stepover) cells apart (the
    /// last on the far edge row) when k > 0, else evenly spread between the
    /// edge rows at the largest spacing <= stepover_mm, between the rows;
    /// never more than stepover_mm apart. Other angles ignore it.
    bool on_grid = false;
    /// Rest finishing: only the parts of each line that run through these
    /// cells (RestRegion::clip) are profiled; nullptr = the whole boundary.
    /// Must outlive the call.
    const RestRegion* region = nullptr;
    /// Fraction of the lines done, from the first OpenMP thread.
    Progress progress;
};

/// The passes in cutting order: lines covering the boundary's extent, spaced
/// at most stepover_mm apart with the first and last on the extent's edges;
/// zigzag reverses every other line; cross adds a second raster at
/// angle + 90 deg. Lines run in parallel on every OpenMP thread.
/// With on_grid (and an axis angle) the first and last lines are the edge
/// rows / columns of cell centres instead of the extent's edges.
/// Throws InputError("stepover", ...) unless stepover_mm > 0.
std::vector<Pass> raster_passes(const DropCutter& drop, const Boundary& boundary,
                                const RasterParams& params);

/// Raster lines on rows of cell centres lose at most this fraction of the stepover.
constexpr double max_grid_line_loss = 0.10;

/// k = floor(stepover / pixel) when k >= 1 lines of k cells lose at most
/// max_grid_line_loss of the stepover (lines on rows of cell centres), else
/// 0 (on_grid lines then lie between the rows).
int grid_line_cells(double pixel_mm, double stepover_mm);

/// The largest distance (mm) between neighbouring lines raster_passes puts
/// down for `params` on `relief` (its first raster), <= params.stepover_mm.
double raster_line_spacing(const HeightField& relief, const Boundary& boundary,
                           const RasterParams& params);

} // namespace basso::toolpath
