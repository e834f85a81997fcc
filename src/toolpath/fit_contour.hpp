#pragma once
// XY curve fitting of contour (waterline) passes, verified against the
// drop-cutter (internal to fit_pass).
#include "basso/toolpath/fit.hpp"

#include <cstddef>
#include <vector>

namespace basso::toolpath::detail {

/// Appends to `out` lines, XY arcs and (params.splines) G5 splines through
/// pass.points as FitParams::drop describes. Needs params.drop.
void fit_contour(const Pass& pass, const FitParams& params, FittedPass& out);

/// A stretch of contour points at one height: indices [first, last] of `p`.
struct ContourRun {
    const std::vector<Vec3>& p;
    std::size_t first = 0;
    std::size_t last = 0;
    const FitParams& params;
    double z() const { return p[first].z; }
};

/// Distance (mm) in XY from (x, y) to the segment a-b.
double segment_distance(double x, double y, const Vec3& a, const Vec3& b);

/// True when the drop-cutter along the XY polyline `xy` (consecutive points
/// joined by chords) stays at most run.params.below_mm above the run's Z.
bool chords_clear(const ContourRun& run, const std::vector<Vec3>& xy);

/// The G5 spline from index i to k of the run (k > i + 2) when it fits
/// within the bounds and (if `verify`) clears the drop-cutter; ok = false
/// otherwise.
struct SplineFit {
    bool ok = false;
    Spline spline;
};
SplineFit fit_spline(const ContourRun& run, std::size_t i, std::size_t k, bool verify = true);

/// Largest k in [i + 2, last] for which ok(k) holds, searched by doubling
/// then bisection (so it assumes ok is roughly monotone); 0 if none found.
template <typename F> std::size_t longest_fit(std::size_t i, std::size_t last, F ok)
{
    std::size_t good = 0, step = 2, bad = last + 1;
    while (i + step <= last) {
        if (!ok(i + step)) {
            bad = i + step;
            break;
        }
        good = i + step;
        step *= 2;
    }
    if (good == 0)
        return 0;
    while (bad - good > 1) {
        const std::size_t mid = good + (bad - good) / 2;
        (ok(mid) ? good : bad) = mid;
    }
    return good;
}

/// longest_fit with a cheap necessary test `geometry` first and the costly
/// full test `full` only on its answer, searching below it if that fails.
template <typename G, typename F>
std::size_t longest_verified(std::size_t i, std::size_t last, G geometry, F full)
{
    const std::size_t k = longest_fit(i, last, geometry);
    if (k == 0 || full(k))
        return k;
    return k > i + 2 ? longest_fit(i, k - 1, full) : 0;
}

} // namespace basso::toolpath::detail
