#pragma once
/// Exact drop-cutter against a relief: its cell-centre points or its
/// triangulated surface.
///
/// Surface::points (ARCHITECTURE.md, morph contract): the relief is the set
/// of its cell centres, cell (r, c) a point at (x_of(c), y_of(r), height) —
/// every cell, background included (its stored height is the floor). Nothing
/// exists outside the grid. The tool tip at XY p may go down to
///
///   drop(p) = max over cells q with |q - p| <= R of  h(q) - t(|q - p|)
///
/// which is exactly morph::cl_surface at cell centres, and exact (not
/// interpolated) everywhere else. Cost O(R^2 / pixel^2) per point.
///
/// Surface::triangles: the triangulated height field relief.stl shows
/// (morph::TriangleDrop: the cell centres as vertices, two triangles per
/// 2 x 2 block): the maximum also over every edge and facet point within
/// reach, which between cell centres lies above the points' drop by up to a
/// cell's slope (0.017 mm on 0.2 mm cells of a smooth relief, more at steps).
/// morph::cl_surface_triangles at cell centres. The relief's heights must be
/// finite (the machine relief is).
#include "basso/core/height_field.hpp"
#include "basso/morph/triangle_drop.hpp"
#include "basso/tool/cutter.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace basso::toolpath {

enum class Surface { points, triangles };

class DropCutter {
public:
    /// `relief`: heights in machine Z (mm), pixel in mm; kept by reference,
    /// it must outlive the DropCutter. Non-finite heights count as -infinity.
    /// `rim_margin_mm` >= 0 grows the cutter sideways: the profile becomes
    /// t(max(0, d - margin)) out to R + margin. Its drop-cutter at p is >= the
    /// exact one at every point within the margin of p, so rounding the path's
    /// XY to the post's precision (<= margin) cannot gouge, even on walls and
    /// at jumps. margin 0: the exact drop-cutter above.
    DropCutter(const HeightField& relief, const tool::Cutter& cutter, double rim_margin_mm = 0.0,
               Surface surface = Surface::points);

    /// Lowest tool-tip Z (mm) at machine XY (mm) that touches no cell (no
    /// triangle); -infinity when nothing lies within the cutter's radius.
    double at(double x, double y) const noexcept;

    /// An upper bound of at() over the whole XY segment a-b: max over cells q
    /// within R of the segment of h(q) - t(dist(q, segment)) (t grows with
    /// distance, so no point of the segment can do better). Tight where the
    /// drop-cutter is highest at an end; shows a narrow peak that samples miss.
    /// Triangles: also each block's highest vertex minus t at the block's
    /// distance from the segment (TriangleDrop::segment_bound).
    double segment_bound(double ax, double ay, double bx, double by) const noexcept;

    const HeightField& relief() const noexcept { return *m_relief; }
    const tool::Cutter& cutter() const noexcept { return m_cutter; }
    Surface surface() const noexcept { return m_tri ? Surface::triangles : Surface::points; }
    /// The rim margin (mm) the constructor was given (>= 0).
    double rim_margin() const noexcept { return m_margin; }
    /// Surface::triangles: the faces' drop-cutter (same cutter and margin); else null.
    const morph::TriangleDrop* triangles() const noexcept { return m_tri.get(); }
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
    std::shared_ptr<const morph::TriangleDrop> m_tri; // Surface::triangles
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
        return profile_height(std::min(rad, std::sqrt(d2)));
    }
    /// tool::Cutter::height_at(r) for 0 <= r <= radius, with its angle
    /// functions computed once: the same operations on the same values, so
    /// the same result bit for bit.
    double profile_height(double r) const noexcept
    {
        switch (m_cutter.shape()) {
        case tool::Shape::bull:
            return r <= m_k0 ? 0.0 : arc_height(m_cutter.corner_radius(), r - m_k0);
        case tool::Shape::vbit:
            return r <= m_cutter.tip_radius() ? 0.0 : (r - m_cutter.tip_radius()) / m_k0;
        case tool::Shape::tapered_ball:
            if (r <= m_k0)
                return arc_height(m_cutter.tip_radius(), r);
            return m_k1 + (r - m_k0) / m_k2;
        default:
            return m_cutter.height_at(r);
        }
    }
    static double arc_height(double rc, double x) noexcept
    {
        const double under = rc * rc - x * x;
        return rc - std::sqrt(std::max(under, 0.0));
    }
    /// The distance (mm) from the axis (or a segment) beyond which no cell
    /// can beat `best`: even the relief's highest cell, less the lift there,
    /// lies under it (by 1e-9 mm or more). The whole reach for best = -inf.
    /// A tall tool's footprint (a tapered ball's shank, a V-bit's cone) is
    /// mostly far too high to touch: the scans go no further than this.
    double reach_above(double best) const noexcept;
    /// The points' scans of at() and segment_bound() over the cells within
    /// `cut` (<= the reach) of the axis / of the segment a-b: raise `best`.
    void scan_at(double x, double y, double cut, double& best) const noexcept;
    void scan_segment(double ax, double ay, double bx, double by, double cut,
                      double& best) const noexcept;
    static constexpr int cut_steps = 512;
    std::vector<double> m_cut_lift; // lift at reach * i / cut_steps, then min of those from i on
    double m_top = 0.0;             // the highest finite height (mm)
    double m_r2 = 0.0;
    double m_margin = 0.0;
    double m_floor = 0.0;
    // Profile t(r): flat / ball inline; others through profile_height.
    bool m_flat = false;
    bool m_ball = false;
    // profile_height's constants: bull: flat radius; vbit: tan of the
    // half-angle; tapered ball: tangent radius, its height, tan of the taper.
    double m_k0 = 0.0, m_k1 = 0.0, m_k2 = 0.0;
};

} // namespace basso::toolpath
