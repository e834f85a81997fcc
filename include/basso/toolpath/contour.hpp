#pragma once
/// Contour (waterline) finishing: constant-Z contours of the CL surface.
/// The CL surface is taken on the relief's grid (morph::cl_surface, exact at
/// cell centres); marching squares finds each level's contours with linear
/// interpolation along the cell edges. Every emitted point is then checked
/// against the exact drop-cutter: each grid-edge crossing is moved onto the
/// exact level (of the drop-cutter grown by level_margin_mm), chords are
/// split at level points until the drop-cutter along them stays within 3 %
/// of the tolerance over the level and they are within 30 % of it from the
/// level curve; where no level point can be found the chord follows the
/// drop-cutter profile, raised onto it, so the path is on or above the CL
/// surface at every point (and lies in the XY plane elsewhere).
#include "basso/toolpath/boundary.hpp"
#include "basso/toolpath/drop_cutter.hpp"
#include "basso/toolpath/pass.hpp"

#include <vector>

namespace basso::toolpath {

struct ContourParams {
    double z_step_mm = 0.5; ///< spacing of the levels (> 0)
    double tolerance_mm = 0.01;
    /// The points are placed on the level of the drop-cutter grown sideways
    /// by this much (DropCutter's rim margin, mm): chords and fitted curves
    /// that stray inwards from the points by less than the difference to the
    /// caller's own margin still clear the caller's drop-cutter. Must not be
    /// below that margin.
    double level_margin_mm = 0.002;
};

/// Levels from the top of the CL surface down to its floor (the floor itself
/// is left to a raster), each level's contours as passes (plane horizontal),
/// clipped to the boundary. Throws InputError("stepdown", ...) for a bad step.
std::vector<Pass> contour_passes(const DropCutter& drop, const Boundary& boundary,
                                 const ContourParams& params);

} // namespace basso::toolpath
