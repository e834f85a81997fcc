#pragma once
/// How much fine detail a surface shows, measured the way a relief is seen:
/// in its shading. Issue 16's definition, on a surface (a relief, or a
/// simulated cut of it) and the source depth map it was made from, on the
/// same grid:
///
///  - Both are shaded alike: Lambert shading, light from the upper left
///    (direction (-1, 1, 1), x east, y north), slopes exaggerated by one
///    factor e for both, chosen so that the median slope of the linear
///    relief (below) becomes 0.5.
///  - High-pass: the shading minus its Gaussian blur at sigma = 4 px (masked
///    and normalised, relief::masked_blur); local contrast: the RMS of the
///    high-pass in a Gaussian window of sigma = 3 px.
///  - Pixel sizes are those of a 640 px wide model (the model being the
///    source's silhouette, its foreground): a wider model is first averaged
///    down to 640 cells across (blocks of the silhouette's cells), a
///    narrower one keeps its grid with each sigma (and the erosion below)
///    scaled by (model width in cells) / 640.
///  - Statistics are taken inside the silhouette eroded by 12 px (cells
///    nearer its edge, or the grid's, are left out).
///  - The linear relief is the source rescaled linearly to the surface's
///    range of heights over the silhouette.
///
///   shade gain     = median local contrast of the surface
///                    / median local contrast of the linear relief (linear = 1);
///   shade fidelity = mean over cells of the windowed (sigma = 3 px)
///                    correlation of the two high-passed shadings (1: the
///                    same detail; 0: unrelated). Cells where either
///                    shading is flat in the window are left out.
#include "basso/core/height_field.hpp"

namespace basso::relief {

struct DetailMeasure {
    double shade_gain = 0.0;
    double shade_fidelity = 0.0;
    long long cells = 0; ///< cells the statistics are over (0: none; both values meaningless)
    double scale = 1.0;  ///< model width in cells / 640
    bool valid() const noexcept { return cells > 0; }
};

/// The detail measure of `surface` against `source` (same rows, columns and
/// pixel; the silhouette is source's foreground). Heights in mm. Throws
/// InputError if the grids differ.
DetailMeasure measure_detail(const HeightField& surface, const HeightField& source);

} // namespace basso::relief
