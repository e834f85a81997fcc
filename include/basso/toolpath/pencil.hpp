#pragma once
/// Pencil passes: cuts along the concave creases of the rest material, the
/// valleys an earlier, larger tool could not enter (it touched both walls and
/// stopped above the bottom). There the material it left is thickest.
///
///   d(p)      left(p) - opened(p): the material the earlier tools left above
///             what this tool can leave (rest.hpp), on the relief's grid
///   crease    a cell where d > min_mm and d is highest across the valley:
///             along the direction (of 4: rows, columns, diagonals) where d
///             bends down the most, d(p) >= both neighbours and d(p) exceeds
///             d at `width_mm` on both sides by more than min_mm
///   pencil    crease cells thinned to one-cell curves (Zhang-Suen), traced
///             into polylines of cell centres, smoothed, and dropped with the
///             exact drop-cutter (profile.hpp), so they never gouge
#include "basso/core/height_field.hpp"
#include "basso/tool/cutter.hpp"
#include "basso/toolpath/drop_cutter.hpp"
#include "basso/toolpath/pass.hpp"
#include "basso/toolpath/profile.hpp"
#include "basso/toolpath/rest.hpp"

#include <cstddef>
#include <vector>

namespace basso::toolpath {

/// Crease cells (1) of the leftover d = left - opened as above: `left` and
/// `opened` share one grid (InputError("rest") otherwise); min_mm >= 0,
/// width_mm > 0 (at least one cell is used).
std::vector<unsigned char> crease_cells(const HeightField& left, const HeightField& opened,
                                        double min_mm, double width_mm);

/// One-cell-wide curves of `mask` (rows x cols, row-major): Zhang-Suen
/// thinning (8-connected skeleton; a curve keeps its ends).
std::vector<unsigned char> thinned(std::vector<unsigned char> mask, int rows, int cols);

/// The cells of a thin mask as chains of 8-neighbours (row, col): from each
/// free end (one neighbour), then from what is left (loops), each walk taking
/// edge neighbours before diagonal ones; every cell is in exactly one chain.
/// Chains of fewer than `min_cells` cells are dropped.
std::vector<std::vector<std::pair<int, int>>>
trace_chains(const std::vector<unsigned char>& mask, int rows, int cols, std::size_t min_cells);

struct PencilParams {
    double min_mm = 0.02;   ///< leftover that counts, and the crease's prominence
    double width_mm = 0.25; ///< across-valley distance of the prominence test
    double min_length_mm = 0.5;
    ProfileParams profile; ///< the drop-cutter profile along each smoothed segment
};

/// Pencil passes for `drop`'s cutter: the traced creases of `left` -
/// `opened` (machine XY of cell centres, three passes of [1 2 1] / 4
/// smoothing with fixed ends, then Douglas-Peucker within a quarter cell),
/// each straight piece profiled with drop_profile, so every point is the
/// exact drop-cutter height. One pass per piece: each is straight in XY (the
/// fit measures its deviations vertically along the line), and the pieces
/// of a crease follow each other, end to start. Chains shorter than
/// min_length_mm are dropped. Passes are reversible (pencil lines have no
/// side).
std::vector<Pass> pencil_passes(const DropCutter& drop, const HeightField& left,
                                const HeightField& opened, const PencilParams& params);

/// What the tool leaves cutting along `passes` (CL points, at most a cell
/// apart for a faithful result) on a surface `left`: every cell within the
/// cutter's radius of a point is lowered to point.z + t(distance) where that
/// is lower. Cells between points are not swept (the result may stand a
/// little high there: a conservative estimate of what remains).
void cut_along(HeightField& left, const std::vector<Pass>& passes, const tool::Cutter& cutter);

/// A pencil rest operation's parts: the pencil passes, and the rest region
/// (rest.hpp, grown by the margin) of what they leave.
struct PencilPlan {
    std::vector<Pass> passes;
    RestRegion remaining;
    std::size_t creases = 0; ///< traced creases (each one or more straight passes)
};

/// Plans pencil finishing of `relief` (machine Z) with drop.cutter() after
/// the tools or stock of `rest` (rest_region_for's defaults for min and
/// margin): pencil_passes with width = rest_default_margin(cutter), then
/// cut_along on the surface left, then the rest region of that. Throws as
/// rest_region_for.
PencilPlan plan_pencil(const HeightField& relief, const DropCutter& drop, const RestSettings& rest,
                       double tolerance_mm, const ProfileParams& profile);

} // namespace basso::toolpath
