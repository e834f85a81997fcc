#include "basso/core/error.hpp"
#include "basso/toolpath/plan.hpp"
#include "basso/toolpath/raster.hpp"

#include <cmath>

namespace basso::toolpath {

MachineGrid machine_grid(double pixel_mm, int /*rows*/, int /*cols*/, double stepover_mm)
{
    if (!(pixel_mm > 0) || !std::isfinite(pixel_mm))
        throw InputError("grid", "the relief's pixel must be a length > 0");
    if (!(stepover_mm > 0) || !std::isfinite(stepover_mm))
        throw InputError("stepover", "must be a length > 0");
    MachineGrid g;
    g.pixel_mm = pixel_mm;
    g.line_cells = grid_line_cells(pixel_mm, stepover_mm);
    g.lines_on_grid = g.line_cells > 0;
    g.spacing_mm = g.lines_on_grid ? g.line_cells * pixel_mm : stepover_mm;
    return g;
}

} // namespace basso::toolpath
