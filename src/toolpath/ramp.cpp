// Ramped entries: after a retract, descend along the start of the next pass
// instead of plunging, so a flat or roughing end mill enters the material
// sideways. The ramp lies over the pass's own XY path, whose start is known
// to be clear down to the pass; it is still checked against the exact
// drop-cutter because a raster pass may climb faster than the ramp descends.
#include "basso/toolpath/links.hpp"

#include "basso/core/linearize.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace basso::toolpath {

namespace {

double xy_distance(const Vec3& a, const Vec3& b)
{
    return std::hypot(b.x - a.x, b.y - a.y);
}

/// Points (XY; Z unused) of one move from `at`, arcs and splines as short chords.
void move_points(const Vec3& at, const Move& m, std::vector<Vec3>& out)
{
    if (const auto* a = std::get_if<Arc>(&m)) {
        // Chords within 0.1 um of the arc: the end of the ramp runs just above the pass.
        linearize(curve(at, *a), 1e-4, out, 100000);
    } else if (const auto* s = std::get_if<Spline>(&m)) {
        linearize(curve(at, *s), 1e-4, out, 4096);
    } else if (const Vec3* end = motion_end(m)) {
        out.push_back(*end);
    }
}

/// The pass's XY path from its start, cut at `max_len` mm.
std::vector<Vec3> stretch(const FittedPass& pass, double max_len)
{
    std::vector<Vec3> out{pass.start}, pts;
    double len = 0.0;
    Vec3 at = pass.start;
    for (const Move& m : pass.moves) {
        pts.clear();
        move_points(at, m, pts);
        for (const Vec3& q : pts) {
            const double d = xy_distance(out.back(), q);
            if (d < 1e-9)
                continue;
            if (len + d >= max_len) {
                const double t = (max_len - len) / d;
                const Vec3& a = out.back();
                out.push_back({a.x + t * (q.x - a.x), a.y + t * (q.y - a.y), 0.0});
                return out;
            }
            out.push_back(q);
            len += d;
        }
        if (const Vec3* end = motion_end(m))
            at = *end;
    }
    return out;
}

double length(const std::vector<Vec3>& s)
{
    double len = 0.0;
    for (std::size_t k = 1; k < s.size(); ++k)
        len += xy_distance(s[k - 1], s[k]);
    return len;
}

/// Which points of the fine polyline `s` a coarse copy needs: its ends and
/// enough others that no skipped point is more than `sag` mm off the chord
/// that skips it (greedy, from the start).
std::vector<bool> coarse_points(const std::vector<Vec3>& s, double sag)
{
    std::vector<bool> keep(s.size(), false);
    keep.front() = keep.back() = true;
    std::size_t from = 0;
    for (std::size_t k = 2; k < s.size(); ++k) {
        const double dx = s[k].x - s[from].x, dy = s[k].y - s[from].y;
        const double len = std::hypot(dx, dy);
        for (std::size_t j = from + 1; j < k; ++j)
            if (len == 0 ||
                std::fabs((s[j].x - s[from].x) * dy - (s[j].y - s[from].y) * dx) / len > sag) {
                keep[k - 1] = true;
                from = k - 1;
                break;
            }
    }
    return keep;
}

/// Back and forth over `s` from its start, as (point, XY length of the
/// chords from the pass start) in reverse cutting order (the pass start
/// first), until the chords add up to `total`. Within `fine` mm (along `s`)
/// of the pass start every point of `s` is used (the ramp is barely above
/// the pass there), farther up only the `keep` ones.
std::vector<std::pair<Vec3, double>>
zigzag(const std::vector<Vec3>& s, const std::vector<bool>& keep, double total, double fine)
{
    std::vector<std::pair<Vec3, double>> out{{s.front(), 0.0}};
    std::size_t at = 0;
    bool forward = true;
    double along = 0.0, h = 0.0;
    while (out.size() < 200000) {
        const std::size_t next = forward ? at + 1 : at - 1;
        along += xy_distance(s[at], s[next]);
        at = next;
        if (at + 1 == s.size() || at == 0)
            forward = !forward;
        if (!keep[at] && along >= fine)
            continue;
        const Vec3& e = out.back().first;
        const double d = xy_distance(e, s[at]);
        if (h + d >= total) {
            const double t = (total - h) / d;
            out.push_back({{e.x + t * (s[at].x - e.x), e.y + t * (s[at].y - e.y), 0.0}, total});
            return out;
        }
        h += d;
        out.push_back({s[at], h});
    }
    return {};
}

/// Every XY of the segment a-b at or above drop-cutter + offset - below.
bool segment_safe(const DropCutter& drop, const Vec3& a, const Vec3& b, const LinkParams& p)
{
    const int n = std::max(1, static_cast<int>(std::ceil(xy_distance(a, b) / 0.5)));
    for (int k = 0; k < n; ++k) {
        const double t0 = static_cast<double>(k) / n, t1 = static_cast<double>(k + 1) / n;
        const double low = std::min(a.z + t0 * (b.z - a.z), a.z + t1 * (b.z - a.z));
        const double bound = drop.segment_bound(a.x + t0 * (b.x - a.x), a.y + t0 * (b.y - a.y),
                                                a.x + t1 * (b.x - a.x), a.y + t1 * (b.y - a.y));
        if (bound + p.offset_mm > low + p.below_mm)
            return false;
    }
    return true;
}

} // namespace

std::vector<Vec3> ramp_entry(const DropCutter& drop, const FittedPass& pass, double top_z,
                             const LinkParams& p)
{
    if (!(p.ramp_deg > 0.0 && p.ramp_deg < 90.0) || !(pass.start.z < top_z))
        return {};
    const double slope = std::tan(p.ramp_deg * std::numbers::pi / 180.0);
    const double total = (top_z - pass.start.z) / slope;
    const double shortest = 0.5 * drop.cutter().diameter();
    // Fine chords where the ramp is within 0.05 mm of the pass start's Z.
    const double fine = 0.05 / slope;
    std::vector<Vec3> s = stretch(pass, total);
    for (double len = length(s); len >= shortest && s.size() > 1; len *= 0.5) {
        s = stretch(pass, len);
        const auto back = zigzag(s, coarse_points(s, 0.005), total, fine);
        if (back.empty())
            break;
        std::vector<Vec3> ramp;
        ramp.reserve(back.size());
        for (auto it = back.rbegin(); it != back.rend(); ++it)
            ramp.push_back({it->first.x, it->first.y, pass.start.z + it->second * slope});
        ramp.front().z = top_z;
        ramp.back() = pass.start;
        bool safe = true;
        for (std::size_t k = 1; k < ramp.size() && safe; ++k)
            safe = segment_safe(drop, ramp[k - 1], ramp[k], p);
        if (safe)
            return ramp;
    }
    return {};
}

} // namespace basso::toolpath
