#include "basso/core/error.hpp"
#include "basso/toolpath/plan.hpp"

#include <cmath>

namespace basso::toolpath {

namespace {

/// Lines this far short of the stepover are accepted as "the stepover".
constexpr double max_loss = 0.10;

MachineGrid grid_for(double pixel_mm, int refine, double stepover_mm)
{
    MachineGrid g;
    g.refine = refine;
    g.pixel_mm = pixel_mm / refine;
    g.line_cells = static_cast<int>(std::floor(stepover_mm / g.pixel_mm + 1e-9));
    g.spacing_mm = g.line_cells * g.pixel_mm;
    return g;
}

bool good(const MachineGrid& g, double stepover_mm)
{
    return g.line_cells >= 1 && g.spacing_mm >= (1.0 - max_loss) * stepover_mm;
}

} // namespace

MachineGrid machine_grid(double pixel_mm, int rows, int cols, double stepover_mm, double max_cells)
{
    if (!(pixel_mm > 0) || !std::isfinite(pixel_mm))
        throw InputError("grid", "the relief's pixel must be a length > 0");
    if (!(stepover_mm > 0) || !std::isfinite(stepover_mm))
        throw InputError("stepover", "must be a length > 0");
    const double cells = static_cast<double>(rows) * cols;
    for (int n = 1; cells * n * n <= max_cells; n += 2) {
        const MachineGrid g = grid_for(pixel_mm, n, stepover_mm);
        if (good(g, stepover_mm))
            return g;
    }
    // Nothing fits: the relief's own grid with lines spread evenly.
    MachineGrid g = grid_for(pixel_mm, 1, stepover_mm);
    g.lines_on_grid = false;
    g.line_cells = 0;
    g.spacing_mm = stepover_mm;
    return g;
}

} // namespace basso::toolpath
