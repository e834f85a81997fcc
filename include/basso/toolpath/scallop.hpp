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
/// the raster the cusp is larger (see the README: the flat-ground rule only).
#include "basso/tool/cutter.hpp"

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

} // namespace basso::toolpath
