#include "basso/toolpath/profile.hpp"

#include <algorithm>
#include <cmath>

namespace basso::toolpath {

namespace {

struct Sampler {
    const DropCutter& drop;
    const ProfileParams& p;
    double ax, ay, ux, uy; // start and unit direction
    std::vector<Vec3>& out;
    bool flat = false;

    double z_at(double s) const
    {
        const double z = drop.at(ax + s * ux, ay + s * uy);
        return std::isfinite(z) ? z : drop.floor_z();
    }
    Vec3 point(double s, double z) const { return {ax + s * ux, ay + s * uy, z}; }

    bool chord_ok(double s0, double z0, double s1, double z1, double s, double z) const
    {
        // A flat end mill's drop-cutter is a staircase: any chord between two
        // levels dips below a step somewhere, so only level chords pass.
        if (flat && std::fabs(z1 - z0) > 1e-9)
            return false;
        const double chord = z0 + (s - s0) / (s1 - s0) * (z1 - z0);
        return z - chord <= p.below_mm && chord - z <= p.above_mm;
    }

    /// Appends the points after s0 up to and including s1.
    void refine(double s0, double z0, double s1, double z1, int depth)
    {
        if (s1 - s0 <= p.min_step_mm || depth > 40) {
            // A jump the bisection could not resolve: go vertical on the low side.
            if (z1 > z0 + p.below_mm)
                out.push_back(point(s0, z1));
            else if (z0 > z1 + p.below_mm)
                out.push_back(point(s1, z0));
            out.push_back(point(s1, z1));
            return;
        }
        // The chord is checked at its quarter points: a midpoint alone misses
        // a drop-cutter that switches between cells inside the interval.
        const double sm = 0.5 * (s0 + s1);
        const double zm = z_at(sm);
        bool fits = chord_ok(s0, z0, s1, z1, sm, zm);
        for (int q = 0; q < 2 && fits; ++q) {
            const double sq = q == 0 ? 0.75 * s0 + 0.25 * s1 : 0.25 * s0 + 0.75 * s1;
            fits = chord_ok(s0, z0, s1, z1, sq, z_at(sq));
        }
        if (fits) {
            // Something higher than both ends hidden between the samples
            // (a cell entering the cutter's rim: a narrow peak) shows here.
            const double bound =
                drop.segment_bound(ax + s0 * ux, ay + s0 * uy, ax + s1 * ux, ay + s1 * uy);
            fits = bound <= std::max(z0, z1) + p.below_mm;
        }
        if (!fits) {
            refine(s0, z0, sm, zm, depth + 1);
            refine(sm, zm, s1, z1, depth + 1);
            return;
        }
        // Only the checked chord is emitted: keeping the midpoint would make
        // two new chords nobody checked.
        out.push_back(point(s1, z1));
    }
};

} // namespace

std::vector<Vec3> drop_profile(const DropCutter& drop, double ax, double ay, double bx, double by,
                               const ProfileParams& params)
{
    std::vector<Vec3> out;
    const double len = std::hypot(bx - ax, by - ay);
    const double ux = len > 0 ? (bx - ax) / len : 1.0;
    const double uy = len > 0 ? (by - ay) / len : 0.0;
    Sampler s{drop, params, ax, ay, ux, uy, out, drop.cutter().shape() == tool::Shape::flat};
    double z0 = s.z_at(0.0);
    out.push_back(s.point(0.0, z0));
    if (len <= 0)
        return out;
    const int n = std::max(1, static_cast<int>(std::ceil(len / params.step_mm)));
    double s0 = 0.0;
    for (int k = 1; k <= n; ++k) {
        const double s1 = k == n ? len : len * k / n;
        const double z1 = s.z_at(s1);
        s.refine(s0, z0, s1, z1, 0);
        s0 = s1;
        z0 = z1;
    }
    // Exact end point (the last sample is computed at len already).
    return out;
}

} // namespace basso::toolpath
