#pragma once
/// Scallop height as the finishing input: the raster spacing that leaves
/// cusps no higher than a given height between neighbouring passes.
///
/// Rule (flat ground): two straight cuts of a rotationally symmetric tool
/// with profile t(r) (tool/cutter.hpp) whose axes are s apart leave, across
/// the cuts, min(t(|x|), t(|s - x|)), highest midway: the cusp is t(s/2).
/// Since t is non-decreasing, the largest s with a cusp <= h is
/// s = 2 * t^-1(h) = 2 * Cutter::radius_at(h): ball 2*sqrt(2Rh - h^2), bull
/// its flat plus the corner's, V-bit its flat tip plus 2*h*tan(half angle),
/// tapered ball its tip ball's, then the cone's. On ground that slopes across
/// the raster, and in valleys, the cusp is larger: steep_cells says where
/// (plan_mill adds a cross pass there).
#include "basso/core/height_field.hpp"
#include "basso/tool/cutter.hpp"

#include <vector>

namespace basso::toolpath {

/// The flat-ground raster spacing (mm) for a scallop (cusp) height of
/// `scallop_mm`: 2 * cutter.radius_at(scallop_mm), at most the diameter.
/// Throws InputError("scallop", ...) for a non-finite or non-positive height
/// and for a flat end mill (it leaves no scallop on flat ground: give a
/// stepover).
double stepover_for_scallop(const tool::Cutter& cutter, double scallop_mm);

/// The cusp height (mm) two flat-ground passes `stepover_mm` apart leave:
/// t(stepover / 2), +infinity beyond the diameter.
double scallop_for_stepover(const tool::Cutter& cutter, double stepover_mm);

/// Steep cells for the scallop rule: 1 where raster lines `stepover_mm` apart
/// in XY, running at `angle_deg` from +X, leave a cusp above `allowed_mm` on
/// the CL surface `cl` (the surface the tool's tip follows, on the relief's
/// grid). The rule: on a slope of gradient g across the lines the cuts are
/// d = s * sqrt(1 + g^2) apart along the surface; a ball leaves a cusp
/// t(d / 2) normal to a plane, t(d / 2) * sqrt(1 + g^2) vertically, and that
/// vertical cusp is taken for every shape (exact for a ball on a plane, an
/// estimate for the others). g is the CL's gradient (central differences,
/// one-sided at the border) dotted with the across direction (-sin a, cos a).
/// Where the CL bends up across the lines (a concave valley) two balls of
/// radius R whose centres lie on a CL curve of curvature k leave a cusp
/// 1 + R k times the flat one: the cusp is multiplied by max(0, 1 + R k),
/// k = z_nn / (1 + g^2)^(3/2), z_nn the CL's second difference across the
/// lines, R the tip radius (the ball's radius, a tapered ball's tip); 1 on the
/// border cells. (The simulated armadillo scallop without it: 4.7 % of the
/// cells above scallop + tolerance, p99 0.040 mm for 0.01.)
/// A cell is steep iff that cusp exceeds allowed_mm (+infinity when d is
/// beyond the diameter). Background cells count like foreground ones (the CL surface
/// covers them too). Throws InputError("scallop", ...) for a non-positive
/// stepover or allowance.
std::vector<unsigned char> steep_cells(const HeightField& cl, const tool::Cutter& cutter,
                                       double stepover_mm, double allowed_mm, double angle_deg);

/// The margin plan_mill grows the steep cells by before it clips the cross
/// pass to them: stepover / 2 + half a cell's diagonal. Lines `stepover_mm`
/// apart leave every cell centre within stepover / 2 of one of them, and the
/// point of that line nearest the centre lies in a cell whose centre is
/// within half a diagonal of it: grown by this, the cross pass runs through
/// that point for every steep cell, so each steep cell's cusp is bounded by
/// that line's cut as over an unclipped cross raster.
double scallop_margin_mm(double stepover_mm, double pixel_mm);

} // namespace basso::toolpath
