#pragma once
/// Drop-cutter profiles along straight XY segments: the CL points a pass is
/// made of, exact at every point and dense enough that the polyline through
/// them follows the true drop-cutter (DropCutter) closely.
#include "basso/toolpath/drop_cutter.hpp"
#include "basso/toolpath/toolpath.hpp"

#include <vector>

namespace basso::toolpath {

struct ProfileParams {
    double step_mm = 0.1;       ///< base spacing of the samples (mm)
    double below_mm = 0.0005;   ///< the chord may lie this far below the drop-cutter at a midpoint
    double above_mm = 0.003;    ///< ... and this far above it
    double min_step_mm = 0.002; ///< no bisection below this spacing
    /// GridRaster::profile_at on triangles: a sample may stand this far above
    /// the drop-cutter, so that faces that cannot beat the vertices by more
    /// are not solved (at 0.05 mm cells, a ball's whole convexity gap). It is
    /// part of above_mm: the chord checks count it. 0: every sample exact.
    double lift_mm = 0.0;
};

/// CL points (x, y, z) from (ax, ay) to (bx, by): z = DropCutter::at(x, y)
/// at every point. A sample interval is bisected while the chord's midpoint
/// lies more than below_mm under or above_mm over the drop-cutter there.
/// Where the drop-cutter jumps (a flat end mill meeting a step) within
/// min_step_mm, a vertical move is inserted at the lower side, so the
/// polyline stays on or above both ends. A point with no cell within reach
/// (outside the grid) takes the relief's floor.
std::vector<Vec3> drop_profile(const DropCutter& drop, double ax, double ay, double bx, double by,
                               const ProfileParams& params);

} // namespace basso::toolpath
