#pragma once
/// Raster finishing: parallel straight passes at any angle, each a drop-cutter
/// profile (profile.hpp) clipped to the boundary.
#include "basso/core/progress.hpp"
#include "basso/toolpath/boundary.hpp"
#include "basso/toolpath/pass.hpp"
#include "basso/toolpath/profile.hpp"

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
    /// Angles that are multiples of 90 deg: put the lines on rows (X) or
    /// columns (Y) of the relief's cell centres, k = floor(stepover / pixel)
    /// cells apart (at least 1; the last line on the far edge row, so never
    /// more than stepover_mm apart), and profile them with GridRaster (exact,
    /// much faster). Other angles ignore it.
    bool on_grid = false;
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

/// The largest distance (mm) between neighbouring lines raster_passes puts
/// down for `params` on `relief` (its first raster), <= params.stepover_mm.
double raster_line_spacing(const HeightField& relief, const Boundary& boundary,
                           const RasterParams& params);

} // namespace basso::toolpath
