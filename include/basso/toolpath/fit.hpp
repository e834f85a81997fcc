#pragma once
/// Curve fitting within the tolerance rule: a fitted path through CL points
/// never lies more than `below_mm` under, nor more than `above_mm` over,
/// the polyline through them (measured vertically for raster passes, in
/// the plane for contours). With the profile's own bounds (profile.hpp) that
/// keeps the cut within 10 % of the tolerance below and the tolerance above
/// the drop-cutter.
#include "basso/toolpath/drop_cutter.hpp"
#include "basso/toolpath/pass.hpp"

namespace basso::toolpath {

struct FitParams {
    double below_mm = 0.0005;
    double above_mm = 0.006;
    bool arcs = true; ///< fit arcs (G2/G3) in the pass's plane
    double min_arc_radius_mm = 0.05;
    double max_arc_radius_mm = 2000.0;
    /// Contours (horizontal passes) only: also fit cubic G5 splines where
    /// arcs do not reach as far. Needs `drop`.
    bool splines = false;
    /// Contours only: the drop-cutter every fitted piece is verified against.
    /// An arc, spline or merged line through contour points at height z is
    /// kept only when it stays within above_mm (XY) of the polyline it
    /// replaces and the exact maximum of `drop` along it (chords of at most
    /// chord_sag_mm sagitta, DropCutter::segment_bound) is <= z + below_mm;
    /// otherwise shorter pieces, down to the input chords, are used.
    /// nullptr: contours get lines only (merged collinear points).
    /// Kept by pointer; it must outlive the fit.
    const DropCutter* drop = nullptr;
    /// Contours: sagitta (mm) of the chords a curve is checked by. Keep it
    /// below the drop-cutter's rim margin minus the post's rounding so the
    /// check is exact for the written curve.
    double chord_sag_mm = 0.0002;
};

/// Points of `points` to keep so that straight lines through them stay
/// within the bounds: merges collinear runs. The first and last points are
/// always kept; kept points are input points (on the CL surface).
/// `vertical`: deviations are in Z over the XY parameter (raster passes);
/// otherwise perpendicular in XY at constant Z (contours).
std::vector<Vec3> fit_lines(const std::vector<Vec3>& points, const FitParams& params,
                            bool vertical);

/// The pass as moves: lines where they fit, arcs in the pass's plane where
/// an arc through three input points stays within the bounds at every
/// input point and every chord midpoint it spans (and is on or above the
/// polyline's points by the same rule). Contours (plane horizontal) with
/// params.drop set: XY arcs and, with params.splines, G5 splines over the
/// constant-Z stretches, each verified against the drop-cutter as FitParams
/// says; lifted points (Z above the level) are joined by lines.
FittedPass fit_pass(const Pass& pass, const FitParams& params);

} // namespace basso::toolpath
