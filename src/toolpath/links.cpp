#include "basso/toolpath/links.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace basso::toolpath {

namespace {

/// The lifted link from a to b (each + clearance) is proven above the
/// drop-cutter + offset + half the clearance: DropCutter::segment_bound over
/// the whole piece against its lower end, halving where that bound is too
/// coarse. Samples alone would miss a cell entering the cutter's rim between
/// them (on a coarse grid a flat end mill's link then cuts a wall corner).
bool link_clears(const DropCutter& drop, const Vec3& a, const Vec3& b, const LinkParams& p,
                 int depth, int max_depth)
{
    const double low = std::min(a.z, b.z) + p.clearance_mm;
    if (low >= drop.segment_bound(a.x, a.y, b.x, b.y) + p.offset_mm + 0.5 * p.clearance_mm)
        return true;
    if (depth >= max_depth)
        return false;
    const Vec3 m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z)};
    return link_clears(drop, a, m, p, depth + 1, max_depth) &&
           link_clears(drop, m, b, p, depth + 1, max_depth);
}

/// The straight link a-b is on or above drop-cutter + offset - below.
bool line_clears(const DropCutter& drop, const Vec3& a, const Vec3& b, const LinkParams& p,
                 int depth)
{
    const double low = std::min(a.z, b.z);
    if (low >= drop.segment_bound(a.x, a.y, b.x, b.y) + p.offset_mm - p.below_mm)
        return true;
    if (depth >= 5)
        return false;
    const Vec3 m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z)};
    return line_clears(drop, a, m, p, depth + 1) && line_clears(drop, m, b, p, depth + 1);
}

} // namespace

bool can_link_direct(const DropCutter& drop, const Vec3& a, const Vec3& b, const LinkParams& p)
{
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (!(len <= p.direct_max_mm))
        return false;
    // Quick rejection where the line dips under the surface at its middle.
    const double mz = 0.5 * (a.z + b.z);
    if (mz < drop.at(0.5 * (a.x + b.x), 0.5 * (a.y + b.y)) + p.offset_mm - p.below_mm)
        return false;
    return line_clears(drop, a, b, p, 0);
}

bool can_stay_down(const DropCutter& drop, const Vec3& a, const Vec3& b, const LinkParams& p)
{
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len > p.max_stay_down_mm)
        return false;
    // Most links clear the surface by far: the proof over the whole link
    // (or its halves, quarters) is a few segment bounds, cheaper than the
    // samples. It implies every sample's check (each sample lies on a piece,
    // at or above the piece's lower end, and at() <= the piece's bound).
    if (link_clears(drop, a, b, p, 0, 2))
        return true;
    // Quick rejection at samples before the full proof.
    const int n = std::max(1, static_cast<int>(std::ceil(len / p.sample_mm)));
    for (int k = 0; k <= n; ++k) {
        const double t = static_cast<double>(k) / n;
        const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
        const double z = a.z + t * (b.z - a.z) + p.clearance_mm;
        if (z < drop.at(x, y) + p.offset_mm + 0.5 * p.clearance_mm)
            return false;
    }
    return link_clears(drop, a, b, p, 0, 12);
}

namespace {

struct Builder {
    Toolpath& path;
    const LinkParams& p;
    double feed = -1.0;

    void set_feed(double f)
    {
        if (f != feed)
            path.feed_rate(f);
        feed = f;
    }
    /// From the safe height onto the start of `pass`: ramp when that is
    /// asked for and safe, else rapid down to the stock top + clearance
    /// and plunge.
    bool approach(const DropCutter& drop, const FittedPass& pass)
    {
        const Vec3& b = pass.start;
        const double floor = std::min(p.safe_z_mm, p.clearance_mm);
        const std::vector<Vec3> ramp =
            b.z < floor ? ramp_entry(drop, pass, floor, p) : std::vector<Vec3>{};
        if (!ramp.empty()) {
            path.rapid({ramp.front().x, ramp.front().y, p.safe_z_mm});
            path.rapid(ramp.front());
            // Never faster down than the plunge rate.
            const double sine = std::sin(p.ramp_deg * std::numbers::pi / 180.0);
            set_feed(std::min(p.feed_mm_min, p.plunge_mm_min / sine));
            for (std::size_t k = 1; k < ramp.size(); ++k)
                path.line(ramp[k]);
            return true;
        }
        path.rapid({b.x, b.y, p.safe_z_mm});
        if (b.z < floor) {
            path.rapid({b.x, b.y, floor});
            set_feed(p.plunge_mm_min);
        } else {
            set_feed(p.feed_mm_min);
        }
        path.line(b);
        return false;
    }
    void retract(const Vec3& a) { path.rapid({a.x, a.y, std::max(a.z, p.safe_z_mm)}); }
    void stay_down(const Vec3& a, const Vec3& b, double clearance)
    {
        set_feed(p.feed_mm_min);
        path.line({a.x, a.y, a.z + clearance});
        path.line({b.x, b.y, b.z + clearance});
        // Down onto the next pass at the plunge rate: it may meet material.
        set_feed(p.plunge_mm_min);
        path.line(b);
    }
    void cut(const FittedPass& pass)
    {
        set_feed(p.feed_mm_min);
        for (const Move& m : pass.moves)
            path.add(m);
    }
};

/// The lift of a stay-down link from a to b, 0 when it must retract. With
/// direct links on (rest finishing: thousands of short links, each going
/// down at the plunge rate) the lowest of 1/10, 1/4 and all of the
/// clearance that can_stay_down proves; else the clearance.
double stay_down_lift(const DropCutter& drop, const Vec3& a, const Vec3& b, const LinkParams& p)
{
    if (p.direct_max_mm > 0)
        for (double share : {0.1, 0.25}) {
            LinkParams low = p;
            low.clearance_mm = share * p.clearance_mm;
            if (can_stay_down(drop, a, b, low))
                return low.clearance_mm;
        }
    return can_stay_down(drop, a, b, p) ? p.clearance_mm : 0.0;
}

} // namespace

namespace {

/// How the tool gets from the end of one pass to the start of the next.
struct LinkChoice {
    bool direct = false; ///< straight along the surface (can_link_direct)
    double lift = 0.0;   ///< else staying down this far above it; 0: retract
};

/// The link before each pass but the first, on all threads: each depends
/// on its two ends alone (thousands of segment bounds a finishing pass).
std::vector<LinkChoice> link_choices(const std::vector<FittedPass>& passes, const DropCutter& drop,
                                     const LinkParams& params)
{
    std::vector<LinkChoice> choices(passes.size());
    const auto n = static_cast<std::ptrdiff_t>(passes.size());
#pragma omp parallel for schedule(dynamic, 16)
    for (std::ptrdiff_t k = 1; k < n; ++k) {
        const Vec3 from = passes[static_cast<std::size_t>(k) - 1].end();
        const Vec3& to = passes[static_cast<std::size_t>(k)].start;
        LinkChoice& choice = choices[static_cast<std::size_t>(k)];
        choice.direct = params.direct_max_mm > 0 && can_link_direct(drop, from, to, params);
        if (!choice.direct)
            choice.lift = stay_down_lift(drop, from, to, params);
    }
    return choices;
}

} // namespace

void link_passes(Toolpath& path, const std::vector<FittedPass>& passes, const DropCutter& drop,
                 const LinkParams& params, LinkStats* stats)
{
    Builder b{path, params};
    LinkStats local;
    const std::vector<LinkChoice> choices = link_choices(passes, drop, params);
    for (std::size_t k = 0; k < passes.size(); ++k) {
        const FittedPass& pass = passes[k];
        if (k == 0) {
            local.ramps += b.approach(drop, pass);
            ++local.retracts;
        } else {
            const Vec3 from = passes[k - 1].end();
            if (choices[k].direct) {
                b.set_feed(params.feed_mm_min);
                path.line(pass.start);
                ++local.direct;
            } else if (const double lift = choices[k].lift; lift > 0) {
                b.stay_down(from, pass.start, lift);
                ++local.stay_down;
            } else {
                b.retract(from);
                local.ramps += b.approach(drop, pass);
                ++local.retracts;
            }
        }
        b.cut(pass);
    }
    if (!passes.empty())
        b.retract(passes.back().end());
    if (stats) {
        stats->retracts += local.retracts;
        stats->stay_down += local.stay_down;
        stats->ramps += local.ramps;
        stats->direct += local.direct;
    }
}

} // namespace basso::toolpath
