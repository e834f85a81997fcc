#pragma once
/// CL surface and opening of a height field by a cutter (ARCHITECTURE.md):
///
///   CL(p) = max_{|d| <= R} h(p + d) - t(|d|)   where the tool tip may go
///   M(p)  = min_{|d| <= R} CL(p - d) + t(|d|)  what the tool leaves
///
/// Both are exact on the grid: every cell centre within the cutter's radius
/// counts (Footprint), with the same float arithmetic a brute-force loop
/// would use (they agree with brute_force.hpp to float rounding, ~1e-6 mm). Cells outside the grid
/// hold no material. Every grid cell holds material at its stored height, background cells
/// included: the relief's background (stored 0) is the flat floor the relief stands on. A
/// non-finite background height counts as 0.
///
/// Cost O(rows * cols * R) for a footprint of R cells in radius: the disk is
/// cut into rows, and for each row offset the profile t(sqrt(dx^2 + dy^2))
/// is convex in dx, so each image row is a 1D upper envelope of shifted
/// copies of it (Felzenszwalb-Huttenlocher style, closed-form crossings for
/// a ball). Runs on every OpenMP thread; with AVX-512 the envelopes of 16
/// row offsets are built side by side in one register (same results). Row
/// offset 0 and every 16th run first, so that each row holds nearly its
/// final value early; then, per row offset, blocks of sources that cannot
/// raise what the rows they reach already hold are skipped, and cells no
/// remaining source can raise are not written (exact: the tests are the
/// float comparisons a full pass would make). The opening skips the cells a
/// tool position touches (there M = h exactly) and computes only the others.
#include "basso/core/height_field.hpp"
#include "basso/tool/cutter.hpp"

namespace basso::morph {

/// The CL surface on the grid extended by `margin_px` cells on each side
/// (0: the input grid), heights in mm of the tool tip. The result has the
/// input's pixel size and mask (margin cells are background); a margin cell
/// with no grid cell within the cutter's radius holds -infinity (nothing to
/// stop the tool). Throws InputError for an empty field, a negative margin
/// or a non-finite foreground height.
HeightField cl_surface(const HeightField& field, const tool::Cutter& cutter, int margin_px = 0);

/// The opening M (mm) on the input grid, the tool allowed to stand up to its
/// radius beyond the grid's edge. M >= h everywhere; M - h is the material
/// the tool cannot reach (0 wherever it fits); opening(M) = M. Same mask and
/// pixel as the input. Throws as cl_surface.
HeightField opening(const HeightField& field, const tool::Cutter& cutter);

/// Both at once (the CL surface is computed only once).
struct Machinable {
    HeightField cl;     ///< CL surface on the input grid
    HeightField opened; ///< opening M on the input grid
};
Machinable machinable(const HeightField& field, const tool::Cutter& cutter);

/// Peak memory (bytes) of `basso machinable` on a rows x cols grid whose
/// cutter reaches `reach_cells` cells (Footprint::reach): 27 B a cell of the
/// grid grown by the reach on every side (the extended CL, its contact
/// counts, the opening, the input; bench/memory_bench), plus the process's
/// own ~8 MB.
double estimated_machinable_bytes(double rows, double cols, double reach_cells);

} // namespace basso::morph
