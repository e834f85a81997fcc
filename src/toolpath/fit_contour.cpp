// XY arcs and G5 splines for contour passes. A contour point at level z has
// the drop-cutter at or below z; a curve between such points may still cut
// into the wall it follows (a chord inside a convex island, an arc bulging
// the wrong way), so every candidate is checked against the exact maximum
// of the drop-cutter along it before it replaces the points.
#include "fit_contour.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace basso::toolpath::detail {

std::size_t planar_run_for_contours(const std::vector<Vec3>& p, std::size_t i, double dist);

double segment_distance(double x, double y, const Vec3& a, const Vec3& b)
{
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((x - a.x) * dx + (y - a.y) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(x - (a.x + t * dx), y - (a.y + t * dy));
}

bool chords_clear(const ContourRun& run, const std::vector<Vec3>& xy)
{
    const DropCutter& drop = *run.params.drop;
    const double limit = run.z() + run.params.below_mm;
    for (std::size_t k = 0; k + 1 < xy.size(); ++k)
        if (drop.segment_bound(xy[k].x, xy[k].y, xy[k + 1].x, xy[k + 1].y) > limit)
            return false;
    return true;
}

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

struct ArcFit {
    bool ok = false;
    double cx = 0, cy = 0, r = 0, sweep = 0; // sweep > 0, radians
    bool ccw = true;
};

/// Angle of (x, y) around the arc's centre, measured from `a0` in the arc's
/// direction, in [0, 2 pi).
double turned(const ArcFit& c, double a0, double x, double y)
{
    double phi = std::atan2(y - c.cy, x - c.cx) - a0;
    if (!c.ccw)
        phi = -phi;
    phi = std::fmod(phi, two_pi);
    return phi < 0 ? phi + two_pi : phi;
}

ArcFit circle_through(const Vec3& a, const Vec3& b, const Vec3& c)
{
    ArcFit f;
    const double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
    const double d = 2.0 * (bx * cy - by * cx);
    if (std::fabs(d) < 1e-15)
        return f;
    const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
    f.cx = a.x + (cy * b2 - by * c2) / d;
    f.cy = a.y + (bx * c2 - cx * b2) / d;
    f.r = std::hypot(a.x - f.cx, a.y - f.cy);
    f.ccw = d > 0;
    f.ok = std::isfinite(f.r);
    return f;
}

/// Points along the arc from p[i], chords of at most `sag` sagitta.
std::vector<Vec3> arc_chords(const ArcFit& c, const Vec3& start, double sag)
{
    const double half = sag < c.r ? std::acos(1.0 - sag / c.r) : std::numbers::pi / 2;
    const int n = std::clamp(static_cast<int>(std::ceil(c.sweep / (2.0 * half))), 1, 200000);
    const double a0 = std::atan2(start.y - c.cy, start.x - c.cx);
    const double rot = c.ccw ? 1.0 : -1.0;
    std::vector<Vec3> out;
    out.reserve(n + 1);
    for (int k = 0; k <= n; ++k) {
        const double a = a0 + rot * c.sweep * k / n;
        out.push_back({c.cx + c.r * std::cos(a), c.cy + c.r * std::sin(a), start.z});
    }
    return out;
}

/// The arc through p[i], p[(i+k)/2], p[k] if every point between lies
/// within above_mm of it, in order, and the arc stays within above_mm of
/// every chord it replaces.
ArcFit arc_geometry(const ContourRun& run, std::size_t i, std::size_t k)
{
    const std::vector<Vec3>& p = run.p;
    const FitParams& fp = run.params;
    ArcFit c = circle_through(p[i], p[(i + k) / 2], p[k]);
    if (!c.ok || c.r < fp.min_arc_radius_mm || c.r > fp.max_arc_radius_mm)
        return ArcFit{};
    const double d = fp.above_mm;
    const double a0 = std::atan2(p[i].y - c.cy, p[i].x - c.cx);
    const double rot = c.ccw ? 1.0 : -1.0;
    double prev = 0.0;
    for (std::size_t j = i + 1; j <= k; ++j) {
        const double phi = turned(c, a0, p[j].x, p[j].y);
        if (phi < prev || std::fabs(std::hypot(p[j].x - c.cx, p[j].y - c.cy) - c.r) > d)
            return ArcFit{};
        for (const double t : {0.25, 0.5, 0.75}) {
            const double a = a0 + rot * (prev + t * (phi - prev));
            if (segment_distance(c.cx + c.r * std::cos(a), c.cy + c.r * std::sin(a), p[j - 1],
                                 p[j]) > d)
                return ArcFit{};
        }
        prev = phi;
    }
    // A (nearly) whole turn is left to lines: its ends are ambiguous once rounded.
    if (prev < 1e-9 || prev > two_pi - 0.05)
        return ArcFit{};
    c.sweep = prev;
    return c;
}

ArcFit fit_arc(const ContourRun& run, std::size_t i, std::size_t k)
{
    ArcFit c = arc_geometry(run, i, k);
    if (c.ok && !chords_clear(run, arc_chords(c, run.p[i], run.params.chord_sag_mm)))
        c.ok = false;
    return c;
}

/// Longest merged line from i within the run whose whole length clears the
/// drop-cutter (the input chords themselves are taken as they are).
std::size_t line_end(const ContourRun& run, std::size_t i)
{
    std::size_t k = std::min(run.last, planar_run_for_contours(run.p, i, run.params.below_mm));
    while (k > i + 1 && !chords_clear(run, {run.p[i], run.p[k]}))
        k = i + (k - i) / 2;
    return std::max(k, i + 1);
}

/// Ends of the constant-Z stretches: last_of[j] = the last index of j's stretch.
std::vector<std::size_t> stretch_ends(const std::vector<Vec3>& p)
{
    std::vector<std::size_t> last_of(p.size());
    for (std::size_t j = p.size(); j-- > 0;)
        last_of[j] = j + 1 < p.size() && p[j + 1].z == p[j].z ? last_of[j + 1] : j;
    return last_of;
}

} // namespace

void fit_contour(const Pass& pass, const FitParams& params, FittedPass& out)
{
    const std::vector<Vec3>& p = pass.points;
    const std::vector<std::size_t> last_of = stretch_ends(p);
    std::size_t i = 0, first = 0;
    while (i + 1 < p.size()) {
        if (last_of[i] == i) { // a lifted point or the end of a stretch: a plain chord
            out.moves.push_back(Line{p[i + 1]});
            first = ++i;
            continue;
        }
        const ContourRun run{p, first, last_of[i], params};
        const std::size_t k_line = line_end(run, i);
        std::size_t k_arc = 0, k_spline = 0;
        if (params.arcs && run.last >= i + 2)
            k_arc = longest_verified(
                i, run.last, [&](std::size_t k) { return arc_geometry(run, i, k).ok; },
                [&](std::size_t k) { return fit_arc(run, i, k).ok; });
        // A spline is tried only where it could reach past the arc and the line.
        const std::size_t beat = std::max(k_arc, k_line + 1) + 1;
        if (params.splines && run.last >= std::max(beat, i + 3) &&
            fit_spline(run, i, std::max(beat, i + 3), false).ok)
            k_spline = longest_verified(
                i + 1, run.last, [&](std::size_t k) { return fit_spline(run, i, k, false).ok; },
                [&](std::size_t k) { return fit_spline(run, i, k).ok; });
        if (k_spline > std::max(k_arc, k_line + 1)) {
            out.moves.push_back(fit_spline(run, i, k_spline).spline);
            i = k_spline;
        } else if (k_arc > k_line + 1) {
            const ArcFit c = fit_arc(run, i, k_arc);
            out.moves.push_back(
                Arc{Plane::xy,
                    c.ccw ? ArcDirection::counterclockwise : ArcDirection::clockwise,
                    {c.cx, c.cy, p[i].z},
                    p[k_arc]});
            i = k_arc;
        } else {
            out.moves.push_back(Line{p[k_line]});
            i = k_line;
        }
    }
}

} // namespace basso::toolpath::detail
