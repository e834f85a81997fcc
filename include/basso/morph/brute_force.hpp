#pragma once
/// Brute-force references for the CL surface and the opening: the same
/// definitions as cl_surface.hpp, evaluated directly in O(rows * cols * R^2):
/// every cell of every footprint, the same float arithmetic (h - t(|d|) with
/// the Footprint's table), vectorised and on every thread. For tests and
/// benchmarks only; use cl_surface() / opening() in real work.
#include "basso/core/height_field.hpp"
#include "basso/tool/cutter.hpp"

#include <limits>

namespace basso::morph {

/// As cl_surface(field, cutter, margin_px). Throws as cl_surface.
HeightField brute_force_cl_surface(const HeightField& field, const tool::Cutter& cutter,
                                   int margin_px = 0);
/// As opening(field, cutter). Throws as cl_surface.
HeightField brute_force_opening(const HeightField& field, const tool::Cutter& cutter);

/// The triangulated height field (the surface relief.stl shows): every cell
/// centre is a vertex at its stored height (every cell, background included;
/// a non-finite height counts as 0), each 2 x 2 block of centres split into
/// two triangles along the diagonal whose ends differ less (SW-NE on a tie),
/// as io's relief mesh does; nothing outside the hull of the centres. Its
/// drop-cutter at machine XY (x, y) in mm:
///
///   CL_tri(p) = max over surface points s with |s_xy - p| <= R of
///               h_lin(s) - t(|s_xy - p|)
///
/// (-infinity when no surface point is within R). On one triangle h_lin is
/// linear and t(|.|) convex, so the function is concave on triangle ∩ disk:
/// its maximum is a vertex, a point of an edge clipped to the disk (a 1D
/// concave maximum, golden-section search), the facet point where the tool's
/// slope meets the facet's gradient (ray search along the gradient), or the
/// rim point uphill. Exact to ~1e-9 mm; a test oracle, O(R^2) triangles per
/// point (pruned by the best value so far). Throws as cl_surface.
struct SurfaceContact {
    double z = -std::numeric_limits<double>::infinity(); ///< CL_tri: tool tip height (mm)
    double x = 0.0, y = 0.0, h = 0.0; ///< a surface point the tool touches there (mm)
};
SurfaceContact brute_force_triangle_drop(const HeightField& field, const tool::Cutter& cutter,
                                         double x, double y);
/// CL_tri at every cell centre, on every thread; same size, pixel and mask as
/// the field. Throws as cl_surface.
HeightField brute_force_triangle_cl(const HeightField& field, const tool::Cutter& cutter);

} // namespace basso::morph
