#pragma once
/// Exact drop-cutter against the cell-centre model of a relief.
///
/// Model (ARCHITECTURE.md, morph contract): the relief is the set of its cell
/// centres, cell (r, c) a point at (x_of(c), y_of(r), height) — every cell,
/// background included (its stored height is the floor). Nothing exists
/// outside the grid. The tool tip at XY p may go down to
///
///   drop(p) = max over cells q with |q - p| <= R of  h(q) - t(|q - p|)
///
/// which is exactly morph::cl_surface at cell centres, and exact (not
/// interpolated) everywhere else. Cost O(R^2 / pixel^2) per point.
#include "basso/core/height_field.hpp"
#include "basso/tool/cutter.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace basso::toolpath {

class DropCutter {
public:
    /// `relief`: heights in machine Z (mm), pixel in mm; kept by reference,
    /// it must outlive the DropCutter. Non-finite heights count as -infinity.
    /// `rim_margin_mm` >= 0 grows the cutter sideways: the profile becomes
    /// t(max(0, d - margin)) out to R + margin. Its drop-cutter at p is >= the
    /// exact one at every point within the margin of p, so rounding the path's
    /// XY to the post's precision (<= margin) cannot gouge, even on walls and
    /// at jumps. margin 0: the exact drop-cutter above.
    DropCutter(const HeightField& relief, const tool::Cutter& cutter, double rim_margin_mm = 0.0);

    /// Lowest tool-tip Z (mm) at machine XY (mm) that touches no cell;
    /// -infinity when no cell lies within the cutter's radius.
    double at(double x, double y) const noexcept;

    /// An upper bound of at() over the whole XY segment a-b: max over cells q
    /// within R of the segment of h(q) - t(dist(q, segment)) (t grows with
    /// distance, so no point of the segment can do better). Tight where the
    /// drop-cutter is highest at an end; shows a narrow peak that samples miss.
    double segment_bound(double ax, double ay, double bx, double by) const noexcept;

    const HeightField& relief() const noexcept { return *m_relief; }
    const tool::Cutter& cutter() const noexcept { return m_cutter; }
    /// Lowest relief height (mm): the floor.
    double floor_z() const noexcept { return m_floor; }
    /// Squared reach (mm^2): a cell counts when its squared XY distance from
    /// the axis is <= this (radius + margin, with the footprint's rim slack).
    double reach2() const noexcept { return m_r2; }
    /// The (grown) cutter's height t (mm) over a cell at squared XY distance
    /// d2 <= reach2(): the same arithmetic at() uses, so a caller scanning
    /// cells itself gets bit-identical drop heights.
    double lift_at(double d2) const noexcept { return lift(d2, m_cutter.radius()); }

private:
    const HeightField* m_relief;
    tool::Cutter m_cutter;
    double lift(double d2, double rad) const noexcept
    {
        if (m_flat)
            return 0.0;
        if (m_margin > 0.0) {
            // The cutter grown by the margin: t(max(0, d - margin)).
            const double d = std::max(0.0, std::sqrt(d2) - m_margin);
            d2 = d * d;
        }
        if (m_ball)
            return rad - std::sqrt(std::max(0.0, rad * rad - d2));
        return m_cutter.height_at(std::min(rad, std::sqrt(d2)));
    }
    double m_r2 = 0.0;
    double m_margin = 0.0;
    double m_floor = 0.0;
    // Profile t(r) tabulated in r^2 for speed (flat / ball exact; others
    // fall back to the cutter's closed form).
    bool m_flat = false;
    bool m_ball = false;
};

} // namespace basso::toolpath
