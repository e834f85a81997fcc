#pragma once
/// Roughing: constant-Z layers every stepdown, each a raster of flat passes
/// over the region where the roughing tool can stand at that Z and still
/// leave `allowance` above the relief (measured vertically, through the
/// exact drop-cutter, everywhere along a line, not only at samples: each
/// line is scanned once for every layer at every cell centre's X, and the
/// ends of its passes are found to 1e-4 mm). Where the tool can stand at a layer, the layer above
/// stopped higher, so material is left there: no pass cuts air (nor runs
/// outside the boundary). Passes of a layer are ordered greedily, nearest
/// end first, so that most links stay down.
#include "basso/toolpath/boundary.hpp"
#include "basso/toolpath/cutting_data.hpp"
#include "basso/toolpath/drop_cutter.hpp"
#include "basso/toolpath/pass.hpp"

#include <vector>

namespace basso::toolpath {

struct RoughParams {
    double stepdown_mm = 1.0;                   ///< > 0
    double allowance_mm = default_allowance_mm; ///< >= 0
    double stepover_mm = 1.0;                   ///< > 0, between raster lines of a layer
    double top_z_mm = 0.0;                      ///< stock top
};

/// The passes, layer by layer from the top, each layer's passes in cutting
/// order. Throws InputError("stepdown" / "allowance" /
/// "rough stepover", ...) for bad values.
std::vector<Pass> roughing_passes(const DropCutter& drop, const Boundary& boundary,
                                  const RoughParams& params);

} // namespace basso::toolpath
