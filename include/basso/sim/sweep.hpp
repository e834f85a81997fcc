#pragma once
/// The exact sweep of a cutter along a straight segment.
///
/// For a tool of profile t(r) (tool/cutter.hpp) moving its tip from P0 to P1,
/// the lowest point of the swept tool above a point q of the XY plane is
///   z_cut(q) = min over s in [0, 1] of z(s) + t(|q - xy(s)|),  |q - xy(s)| <= R.
/// Along the segment the distance is convex in s and t is convex and
/// non-decreasing, so the bracket is convex in s: its minimum is the root of
/// the derivative clamped to the reachable interval, solved in closed form per
/// profile piece (flat, sphere, cone; the bull's torus by bisection).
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
    };
    static Frame frame(const Segment& segment);

    /// z_cut at (qx, qy) in mm; +infinity where the tool never reaches.
    double lowest_tip(const Frame& f, double qx, double qy) const;

    /// lowest_tip at the n points (x_first + i * step, y), i = 0..n-1, into out[i]
    /// (the hot loop of the simulator: the ball's closed form is inlined here).
    void lowest_tips_row(const Frame& f, double y, double x_first, double step, int n,
                         double* out) const;

    /// The x range [lo, hi] of the swept footprint (the XY stadium of radius R
    /// around the segment) on the line Y = y; false if it misses the line.
    bool footprint_row(const Frame& f, double y, double& lo, double& hi) const;

private:
    enum class Kind { flat, sphere, cone, torus };
    struct Piece {
        Kind kind = Kind::flat;
        double r_lo = 0, r_hi = 0; // radial range
        double a = 0;              // sphere/torus radius; cone slope dt/dr
        double b = 0;              // torus: radius of the torus centre circle
    };
    // The distance alpha >= 0 back along the segment where the bracket is
    // least, for a cell at perpendicular distance v and |slope| m (> 0).
    double best_offset(double v, double m) const;
    double piece_root(const Piece& piece, double v, double m, double lo, double hi) const;

    tool::Cutter m_cutter;
    double m_radius = 0;
    bool m_ball = false; // one sphere piece: the hot path of most finishing programs
    std::vector<Piece> m_pieces;
};

} // namespace basso::sim
