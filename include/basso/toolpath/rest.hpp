#pragma once
/// Rest finishing: limiting a finishing operation to the material earlier
/// operations left, where this tool can cut deeper than they did.
///
///   left(p)   the surface the earlier tools left: the lowest of their
///             openings (each cuts down to its own machinable surface), or
///             the simulated stock after the earlier operations
///   M(p)      this tool's opening of the relief (what it can leave)
///   rest      cells with left - M > min_mm, grown by margin_mm so passes
///             start and end on surface that is already finished
#include "basso/core/height_field.hpp"
#include "basso/tool/cutter.hpp"
#include "basso/toolpath/drop_cutter.hpp"
#include "basso/toolpath/pass.hpp"
#include "basso/toolpath/profile.hpp"
#include "basso/toolpath/rest_region.hpp"
#include "basso/toolpath/toolpath.hpp"

#include <memory>
#include <vector>

namespace basso::toolpath {

/// What a rest operation starts from. Values "< 0" take the default given.
struct RestSettings {
    bool enabled = false;
    /// Tools that already finished the relief (their openings give `left`).
    std::vector<tool::Cutter> from;
    /// Or the surface left before this operation (machine Z, on the relief's
    /// grid), e.g. the simulated stock; used instead of `from` when set.
    std::shared_ptr<const HeightField> left;
    double min_mm = -1.0;    ///< < 0: default_rest_min_tolerances times the tolerance
    double margin_mm = -1.0; ///< < 0: rest_default_margin(tool)
};

/// rest_min_mm's default, in tolerances.
constexpr double default_rest_min_tolerances = 2.0;

/// The margin's default: the radius of the cutter's tip (the ball of a
/// tapered ball nose; the radius of every other cutter).
double rest_default_margin(const tool::Cutter& cutter);

/// The surface `tools` leave on `relief`: per cell, the lowest of their
/// openings (morph::opening). Throws InputError("rest", ...) for no tools.
HeightField surface_left_by(const HeightField& relief, const std::vector<tool::Cutter>& tools);

/// Cells where left - opened > min_mm, grown by margin_mm (RestRegion::grown).
/// `left` and `opened` share one grid. Throws InputError("rest min" /
/// "rest margin") for a negative or non-finite value, InputError("rest") for
/// grids that differ.
RestRegion rest_region(const HeightField& left, const HeightField& opened, double min_mm,
                       double margin_mm);

/// The region `settings` give for finishing `relief` (machine Z) with
/// `cutter` at `tolerance_mm`: left from settings.left or settings.from,
/// opened = morph::opening(relief, cutter). Throws as above, and
/// InputError("rest", ...) when settings give no earlier surface or a
/// surface on another grid.
RestRegion rest_region_for(const HeightField& relief, const tool::Cutter& cutter,
                           const RestSettings& settings, double tolerance_mm);

/// The pieces of `passes` that run through region cells: each segment is
/// cut exactly where it enters or leaves a region cell (RestRegion::clip,
/// Z interpolated along the segment, so every piece lies on the original
/// path); pieces shorter than 1e-6 mm are dropped. Order and direction kept.
std::vector<Pass> clip_passes(const std::vector<Pass>& passes, const RestRegion& region);

/// Joins consecutive passes that lie on one straight XY line, run the same
/// way and are at most `max_gap_mm` apart (the next starts ahead of where the
/// one before ends): the tool goes on along the line over the gap, on the
/// drop-cutter profile there (drop_profile with `profile`: exact heights, no
/// link to prove), instead of stopping, lifting and entering again. Rest
/// raster pieces of one line come out of raster_passes in this order.
std::vector<Pass> bridge_gaps(std::vector<Pass> passes, const DropCutter& drop, double max_gap_mm,
                              const ProfileParams& profile);

/// Joins consecutive fitted passes whose end and next start are at most
/// `max_mm` apart in XY: the tool goes on from the one to the other along
/// drop_profile with `profile` (exact drop-cutter heights, lifted by lift_mm
/// as the passes' own points were, see plan_mill), as straight feed moves,
/// instead of a link that lifts, crosses and plunges at the plunge rate:
/// rest pieces are short, and every such link stopped the tool four times
/// (the armadillo rest pass: 3,996 of them). Order and moves kept.
std::vector<FittedPass> join_on_surface(std::vector<FittedPass> passes, const DropCutter& drop,
                                        double max_mm, const ProfileParams& profile,
                                        double lift_mm);

/// What a toolpath spends inside a rest region.
struct RegionUse {
    double cut_mm = 0.0; ///< feed-move path (lines, arcs, splines) over region cells (XY)
    double feed_s = 0.0; ///< that path at its programmed feed rates
};

/// Measures the feed moves of `path` over the cells of `region`: each line
/// exactly (RestRegion::clip, its 3D length in proportion), arcs and
/// splines by their linearization within 0.001 mm. Vertical moves count
/// when their XY is inside. Rapids are not cutting and do not count.
RegionUse use_inside(const Toolpath& path, const RestRegion& region);

/// The passes in nearest-neighbour order: from the first pass's end, the pass
/// whose start (or, if `reversible`, either end: it is then reversed) is
/// nearest in XY comes next. Bucketed on a grid, about O(n) for evenly spread
/// pieces.
std::vector<Pass> order_nearest(std::vector<Pass> passes, bool reversible);

} // namespace basso::toolpath
