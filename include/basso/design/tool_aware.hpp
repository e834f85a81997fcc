#pragma once
/// Tool-aware relief (issue 16): a relief designed for the tool that will
/// finish it, so that what the tool can cut keeps the relief's detail.
///
/// An ordinary relief loses its finest detail to the finishing tool: where a
/// valley is narrower than the tool the cut fills it with the tool's arc,
/// which both lowers the shading contrast and changes the valley's shape
/// (measured with relief::measure_detail, 80 mm wide, 4 mm deep, ball
/// 3.175 mm: the armadillo's cut keeps 92 % of the shade gain and its
/// fidelity falls from 0.66 to 0.55). The tool-aware relief instead makes
/// such detail shallower, keeping its shape, and gives the lost contrast back
/// where the tool can follow it:
///
///  1. R = relief::compress(source, params), the ordinary relief, and u, the
///     fraction of its foreground that the tool cannot follow (R's opening
///     stands more than the tolerance above R there).
///  2. R's fine band (R minus its blur at the method's sigma1) is boosted by
///     the factor 1 + fine_boost * u: the contrast step 3 takes out where the
///     tool cannot follow is given back as contrast where it can.
///  3. Base and detail are split at the tool's scale: B = the smoothing of R
///     at detail_scale tool radii, D = R - B, T = B + w D with w = 1. Then,
///     `passes` times, w is lowered where T's opening stands above T by more
///     than the tolerance (w *= 1 - damping * s, s = min(1, gap / 4 tol)
///     spread over half that scale), so the detail the tool cannot follow
///     becomes shallower instead of being filled.
///  4. T's base is stretched (about its lowest point) until T has R's depth;
///     the base is smooth at the tool's scale, so this adds no curvature the
///     tool cannot follow (stretching all of T did, and cost fidelity). The
///     result is the opening of T: the tool can cut all of it (its opening
///     is itself, except at the silhouette's foot, where the background stays
///     at 0). Its highest point is R's depth above the background; where
///     R's deepest points lie in pockets narrower than the tool its lowest
///     point is above 0 (measured: 0.1-0.35 mm at 80 mm and 4 mm with a
///     3.175 mm ball), as the tool's cut of R would be.
///
/// A tool that fits everywhere (u = 0: a radius -> 0) gives R back. The
/// constants below were chosen with bench/tool_aware_bench on four models
/// (armadillo, bunny, elephant, the medallion) at 640 and 1000 px: a larger
/// detail scale keeps more fidelity up to about 10 radii and loses it beyond
/// 14 on some models; a larger fine boost trades fidelity for shade gain.
#include "basso/core/height_field.hpp"
#include "basso/core/progress.hpp"
#include "basso/relief/compress.hpp"
#include "basso/tool/cutter.hpp"

namespace basso::design {

struct ToolAwareOptions {
    double tolerance_mm = 0.01; ///< gap at which the tool "cannot follow" (> 0)
    double fine_boost = 2.5;    ///< step 2's factor per unit of u (>= 0)
    double detail_scale = 10.0; ///< base / detail split, in tool radii (> 0)
    double damping = 0.75;      ///< step 3's reduction where the gap is 4 tol, in (0, 1]
    int passes = 4;             ///< step 3's passes (>= 0)
};

struct ToolAwareStats {
    relief::ReliefStats relief;   ///< of the ordinary relief (step 1)
    double unfollowed_before = 0; ///< u: fraction of the foreground, ordinary relief
    double unfollowed_after = 0;  ///< the same for T before its opening (step 4)
    double boost = 1.0;           ///< step 2's factor
};

/// The tool-aware relief of `source` (heights and pixel in mm; the pixel
/// must be known) for `cutter`, at the depth or ratio of `params`. Throws
/// InputError for bad options or a source without a pixel size, and what
/// relief::compress throws.
HeightField tool_aware_relief(const HeightField& source, const relief::ReliefParams& params,
                              const tool::Cutter& cutter, const ToolAwareOptions& options = {},
                              const Progress& progress = {}, ToolAwareStats* stats = nullptr);

} // namespace basso::design
