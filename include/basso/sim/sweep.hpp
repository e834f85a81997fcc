#pragma once
/// The exact sweep of a cutter along a straight segment.
///
/// For a tool of profile t(r) (tool/cutter.hpp) moving its tip from P0 to P1,
/// the lowest point of the swept tool above a point q of the XY plane is
///   z_cut(q) = min over s in [0, 1] of z(s) + t(|q - xy(s)|),  |q - xy(s)| <= R.
/// Along the segment the distance is convex in s and t is convex and
/// non-decreasing, so the bracket is convex in s: its minimum is the root of
/// the derivative clamped to the reachable interval, solved in closed form per
/// profile piece (flat, sphere, cone; the bull's torus by Newton steps
/// guarded by Illinois secant steps, torus_root in sweep.cpp).
///
/// Chains. Where the clamped minimum of a segment is at an end point P, its
/// value is the tool standing at P. When the previous segment ends at P (or the
/// next one starts there) that tool position belongs to it too, so the cell
/// is cut at least as low by the neighbour: a segment of a chain then needs
/// only the cells whose clamped minimum is inside it, plus, at a shared end,
/// the cells whose minimum is at that end for both neighbours (a valley or
/// the outside of a corner). needed_row gives an x range per footprint row
/// that holds them; every cell outside it is cut at least as low by a
/// neighbour, so sweeping only that range gives the same surface as sweeping
/// every footprint. A bull's minimum lies so far ahead that, where the rows
/// run across the move, that range holds whole chords of which only a
/// crescent is needed: excluded_middle narrows it and cuts a middle out.
///
/// Reach. A tool whose tip goes no lower than z_low cuts nothing above
/// z_low + t(rho) at distance rho from its axis: where the material is no
/// higher than `top`, only the cells within reach(top - z_low) of the segment
/// can be lowered (the tapered ball's 6.35 mm shank touches a stock 3 mm deep
/// with its 1.6 mm tip). The simulator sweeps only those (footprint_row with
/// that radius): the same surface, every other cell's sweep is above `top`.
#include "basso/tool/cutter.hpp"

#include <vector>

namespace basso::sim {

/// A straight segment of the tool tip in mm, and the motion it belongs to.
struct Segment {
    double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
    int motion = 0;
};

class Sweeper {
public:
    /// Precomputes the profile pieces of `cutter`.
    explicit Sweeper(const tool::Cutter& cutter);

    double radius() const noexcept { return m_radius; }

    /// A segment prepared for many queries.
    struct Frame {
        double x0 = 0, y0 = 0, z0 = 0;
        double ux = 1, uy = 0;  // XY unit direction
        double length = 0;      // XY length; 0 for a plunge
        double slope = 0;       // dz per mm of XY travel
        double z_low = 0;       // lower end (plunges)
        double ball_factor = 0; // |slope| / sqrt(1 + slope^2), for the ball's closed form
        double x1 = 0, y1 = 0;
        double max_offset = -1; // max_offset(slope) once known (prepare), else < 0
    };
    static Frame frame(const Segment& segment);
    /// frame() with max_offset filled in (needed_row asks for it on every row).
    Frame prepare(const Segment& segment) const;

    /// z_cut at (qx, qy) in mm; +infinity where the tool never reaches.
    double lowest_tip(const Frame& f, double qx, double qy) const;

    /// lowest_tip at the n points (x_first + i * step, y), i = 0..n-1, into out[i]
    /// (the hot loop of the simulator: the ball's closed form is inlined here).
    void lowest_tips_row(const Frame& f, double y, double x_first, double step, int n,
                         double* out) const;

    /// The x range [lo, hi] of the swept footprint (the XY stadium of radius R
    /// around the segment) on the line Y = y; false if it misses the line.
    bool footprint_row(const Frame& f, double y, double& lo, double& hi) const
    {
        return footprint_row(f, y, m_radius, lo, hi);
    }
    /// The same for the stadium of radius `radius` (<= radius()).
    bool footprint_row(const Frame& f, double y, double radius, double& lo, double& hi) const;

    /// The largest distance from the axis where the tool surface is at most
    /// `depth` above the tip: the largest rho <= radius() with t(rho) <= depth
    /// (the whole radius once depth >= t(radius())); -1 when depth < 0. Closed
    /// form per profile piece. t(rho) > depth beyond it.
    double reach(double depth) const;

    /// How a segment is linked to its neighbours in program order.
    struct Links {
        /// The previous segment ends exactly (x, y, z) at this one's start.
        bool start_shared = false;
        /// The next segment starts exactly at this one's end and is swept
        /// after it (it has start_shared).
        bool end_shared = false;
        /// With end_shared: the next segment's frame if it is not a plunge
        /// (length > 0), else nullptr (a plunge sweeps its whole disc).
        const Frame* next = nullptr;
    };

    /// An x range [lo, hi] inside footprint_row on the line Y = y that holds
    /// every cell whose clamped minimum over the segment is strictly inside it,
    /// at a start that is not shared, at an end that is not shared, or, at a
    /// shared end, at that end for both this segment and links.next. The whole
    /// footprint row for a plunge or a segment without shared ends. False if
    /// there is no such cell on the line.
    bool needed_row(const Frame& f, const Links& links, double y, double& lo, double& hi) const
    {
        return needed_row(f, links, y, lo, hi, m_radius);
    }
    /// needed_row inside the stadium of radius `radius` (<= radius(); the cells
    /// within a segment's reach): [lo, hi] holds every cell of needed_row's
    /// range that footprint_row with `radius` holds.
    bool needed_row(const Frame& f, const Links& links, double y, double& lo, double& hi,
                    double radius) const;

    /// For a bull on a sloped segment of a chain, the cells of needed_row's
    /// range [lo, hi] on the line Y = y that a neighbour cuts at least as
    /// low, so they need not be swept: their clamped minimum is at a shared
    /// start, or at a shared end and not also at the next segment's start
    /// (checked for a next segment sloped the same way or a plunge). Where
    /// the minimum is at the segment's upper end they are outside a range:
    /// [lo, hi] narrows to it; where at its lower end, in a middle: true and
    /// [m_lo, m_hi] inside [lo, hi]. When the rows run across the move, |v|
    /// changes along the row and needed_row's one range holds both
    /// (src/sim/bull_middle.cpp). False and [lo, hi] as given for other tools.
    bool excluded_middle(const Frame& f, const Links& links, double y, double& lo, double& hi,
                         double& m_lo, double& m_hi) const;

    /// needed_row on the n lines Y = y[k] at once: found[k] (0 or 1) and, where
    /// found, lo[k] and hi[k] as needed_row gives them (a segment's rows in
    /// one call: the lines are computed side by side).
    void needed_row_ranges(const Frame& f, const Links& links, const double* y, int n,
                           double radius, double* lo, double* hi, unsigned char* found) const;

    /// A Y range [y_lo, y_hi] (mm) that holds every line Y = y on which
    /// needed_row finds cells: the rows of the needed region, computed once
    /// per segment (a short segment of a chain needs a few of the rows its
    /// footprint covers). The footprint's Y range without shared ends or for
    /// a plunge. False if needed_row finds no cell on any line.
    bool needed_rows(const Frame& f, const Links& links, double& y_lo, double& y_hi) const;

    /// An upper bound of the distance (mm, <= radius()) between a cell's foot
    /// on the segment's line and the point of the segment where the sweep is
    /// lowest, over every cell, for a segment of |slope| `slope`; 0 when level.
    double max_offset(double slope) const;
    /// The frame's max_offset, computed now if prepare() did not.
    double known_offset(const Frame& f) const
    {
        return f.max_offset >= 0.0 ? f.max_offset : max_offset(f.slope);
    }

private:
    enum class Kind { flat, sphere, cone, torus };
    struct Piece {
        Kind kind = Kind::flat;
        double r_lo = 0, r_hi = 0; // radial range
        double a = 0;              // sphere/torus radius; cone slope dt/dr
        double b = 0;              // torus: radius of the torus centre circle
        double h_lo = 0;           // t(r_lo)
    };
    double height(double rho) const;
    // The distance alpha >= 0 back along the segment where the bracket is
    // least, for a cell at perpendicular distance v and |slope| m (> 0).
    double best_offset(double v, double m) const;
    double piece_root(const Piece& piece, double v, double m, double lo, double hi) const;
    void bull_tips_row(const Frame& f, double y, double x_first, double step, int n,
                       double* out) const;
    // Bounds [lo, hi] of the signed offset a (tool centre minus the cell's
    // foot, along the segment) over cells with |v| in [v_min, v_max].
    void offset_range(const Frame& f, double v_min, double v_max, double& lo, double& hi) const;
    /// offset_range over the |v| of the cells [lo, hi] of a line on which
    /// v(x) = -uy x + c2.
    void line_offset_range(const Frame& f, double c2, double lo, double hi, double& a_lo,
                           double& a_hi) const;
    // A bound of -a' over the next segment's cells in [lo, hi] on the line
    // Y = y (needed_row's a_next for a bull: a' >= -a_next there).
    double next_offset_bound(const Frame& next, double y, double lo, double hi) const;

    double m_radius = 0;
    bool m_ball = false; // one sphere piece: the hot path of most finishing programs
    bool m_cone = false; // a cone, after a sphere or flat tip or none: tapered ball, V-bit
    bool m_flat = false; // one flat piece: a flat end mill (roughing, pockets, flat finishing)
    bool m_bull = false; // a flat piece, then a torus: a bull nose
    std::vector<Piece> m_pieces;
};

} // namespace basso::sim
