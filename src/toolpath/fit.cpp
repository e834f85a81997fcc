#include "basso/toolpath/fit.hpp"

#include "fit_arcs.hpp"
#include "fit_contour.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basso::toolpath {

Vec3 FittedPass::end() const
{
    if (moves.empty())
        return start;
    return std::visit(
        [this](const auto& m) -> Vec3 {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, Line> || std::is_same_v<T, Arc> ||
                          std::is_same_v<T, Spline> || std::is_same_v<T, Rapid>)
                return m.end;
            else
                return start;
        },
        moves.back());
}

namespace {

/// Longest vertical chord from `i`: the last index k such that the line from
/// points[i] to points[k] stays within [-below, +above] of every point
/// between. Keeps the feasible slope interval, so it is linear in the run.
std::size_t vertical_run(const std::vector<Vec3>& p, std::size_t i, double below, double above)
{
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    std::size_t best = i + 1;
    for (std::size_t k = i + 1; k < p.size(); ++k) {
        const double ds = std::hypot(p[k].x - p[i].x, p[k].y - p[i].y);
        if (ds < 1e-9)
            return k == i + 1 ? k : best; // a vertical move ends the chord
        const double m = (p[k].z - p[i].z) / ds;
        if (m >= lo && m <= hi)
            best = k;
        lo = std::max(lo, (p[k].z - below - p[i].z) / ds);
        hi = std::min(hi, (p[k].z + above - p[i].z) / ds);
        if (lo > hi)
            break;
    }
    return best;
}

/// The same in XY at constant Z: every point between within `dist` of the chord.
std::size_t planar_run(const std::vector<Vec3>& p, std::size_t i, double dist)
{
    std::size_t best = i + 1;
    for (std::size_t k = i + 2; k < p.size(); ++k) {
        const double dx = p[k].x - p[i].x, dy = p[k].y - p[i].y;
        const double len = std::hypot(dx, dy);
        if (len < 1e-9 || std::fabs(p[k].z - p[i].z) > 1e-9)
            break;
        bool ok = true;
        for (std::size_t j = i + 1; j < k && ok; ++j) {
            const double ex = p[j].x - p[i].x, ey = p[j].y - p[i].y;
            const double along = (ex * dx + ey * dy) / len;
            ok =
                std::fabs(ex * dy - ey * dx) / len <= dist && along >= -1e-9 && along <= len + 1e-9;
        }
        if (!ok)
            break;
        best = k;
    }
    return best;
}

} // namespace

namespace detail {
std::size_t vertical_run_for_arcs(const std::vector<Vec3>& p, std::size_t i, double below,
                                  double above)
{
    return vertical_run(p, i, below, above);
}
std::size_t planar_run_for_contours(const std::vector<Vec3>& p, std::size_t i, double dist)
{
    return planar_run(p, i, dist);
}
} // namespace detail

std::vector<Vec3> fit_lines(const std::vector<Vec3>& points, const FitParams& params, bool vertical)
{
    std::vector<Vec3> out;
    if (points.empty())
        return out;
    out.push_back(points.front());
    std::size_t i = 0;
    while (i + 1 < points.size()) {
        const std::size_t k = vertical ? vertical_run(points, i, params.below_mm, params.above_mm)
                                       : planar_run(points, i, params.below_mm);
        out.push_back(points[k]);
        i = k;
    }
    return out;
}

FittedPass fit_pass(const Pass& pass, const FitParams& params)
{
    FittedPass out;
    if (pass.points.empty())
        return out;
    out.start = pass.points.front();
    if (pass.plane == PassPlane::horizontal && params.drop) {
        detail::fit_contour(pass, params, out);
        return out;
    }
    const bool vertical = pass.plane != PassPlane::horizontal;
    const bool arcs = params.arcs &&
                      (pass.plane == PassPlane::vertical_xz ||
                       pass.plane == PassPlane::vertical_yz || pass.plane == PassPlane::horizontal);
    if (!arcs) {
        const std::vector<Vec3> kept = fit_lines(pass.points, params, vertical);
        for (std::size_t k = 1; k < kept.size(); ++k)
            out.moves.push_back(Line{kept[k]});
        return out;
    }
    detail::fit_with_arcs(pass, params, out);
    return out;
}

} // namespace basso::toolpath
