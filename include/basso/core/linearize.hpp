#pragma once
/// The one lineariser: arcs and splines (geometry.hpp) as polylines within a
/// chord tolerance, and path lengths. The G-code writer uses it for posts that
/// cannot write an arc or a spline, the simulator and the time estimate for
/// every curve they sweep or measure.
#include "basso/core/geometry.hpp"

#include <cstddef>
#include <vector>

namespace basso {

/// Default cap on the points one curve may produce.
constexpr std::size_t max_linearize_points = std::size_t{1} << 22;

/// Appends to `out` the points after the arc's start up to and including its
/// end (exactly `arc.end` last), such that the polyline start, p[0], p[1], ...
/// stays within `tolerance_mm` (> 0) of the arc: equal angular steps with
/// sagitta r (1 - cos(step / 2)) <= tolerance, r the larger of the start and
/// end radii; helices too (w moves linearly along the arc and the chord).
/// Never more than `max_points` points (the tolerance is relaxed if needed).
void linearize(const ArcCurve& arc, double tolerance_mm, std::vector<Vec3>& out,
               std::size_t max_points = max_linearize_points);

/// Same for a cubic Bezier curve: adaptive de Casteljau subdivision until the
/// inner control points are within `tolerance_mm` of the piece's chord (the
/// curve lies inside the control polygon's hull, so its chord error is no
/// larger). `curve.p3` is the last point.
void linearize(const Bezier& curve, double tolerance_mm, std::vector<Vec3>& out,
               std::size_t max_points = max_linearize_points);

/// Helical length in mm: exact for a constant radius, sqrt((r_mean sweep)^2
/// + dw^2).
double path_length(const ArcCurve& arc) noexcept;

/// Length in mm, within 1e-6 relative (adaptive chords of 1e-4 mm and finer).
double path_length(const Bezier& curve);

} // namespace basso
