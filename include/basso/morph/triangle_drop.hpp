#pragma once
/// The exact drop-cutter on the triangulated height field at any XY, fast
/// enough for toolpaths: the surface and CL_tri of brute_force.hpp (every cell
/// centre a vertex, each 2 x 2 block split along the diagonal whose ends
/// differ less, SW-NE on a tie; a non-finite height counts as 0), optionally
/// with the cutter grown sideways by a margin (ContactProfile).
///
/// On one triangle h_lin - t(|s - p|) is concave, so its maximum over the
/// triangle within reach is at a vertex, at the best point of an edge clipped
/// to the disk (ContactProfile::along_line, then clamped: a concave function's
/// maximum over an interval is its free maximum clamped into it) or at the
/// facet point d* uphill of the axis (ContactProfile::along_ray), the axis
/// itself on a level facet. Blocks are pruned by two bounds: their highest
/// vertex minus t at their box's distance from the axis, then the tangent
/// bound (block_tangent): phi(q) = t(|q - p|) is convex on the disk of reach,
/// so it lies above its tangent plane at the block's centre c, and h_lin - phi
/// lies below h_lin minus that plane, linear on each triangle: at most its
/// largest value at the block's four corners. It is tight to the profile's
/// curvature times a cell squared, so on smooth ground only the blocks next
/// to the contact are solved.
#include "basso/core/height_field.hpp"
#include "basso/morph/contact_profile.hpp"
#include "basso/tool/cutter.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace basso::morph {

class TriangleDrop {
public:
    static constexpr double minus_inf = -std::numeric_limits<double>::infinity();
    /// above() and above_block() skip a face whose bound beats the floor by
    /// no more than this (mm): the bounds carry rounding slack of about
    /// 1e-11, so on level ground every face would tie with the vertices and be
    /// solved for nothing. The contact is exact to within it.
    static constexpr double bound_tie = 1e-10;

    /// One triangle of the surface: the block with NW corner (r, c), k = 0 or
    /// 1 its two triangles; k = 2 the segment from (r, c) to the next centre
    /// of a single-row or single-column field. r = -1: none.
    struct Face {
        int r = -1, c = 0, k = 0;
    };
    struct Contact {
        double z = minus_inf; ///< tool tip height (mm)
        Face face;            ///< a face that gives it (none: below `above`)
    };

    /// `field` (heights in mm) is kept by reference and must outlive this.
    /// Throws as cl_surface for an empty field or a non-finite foreground height.
    TriangleDrop(const HeightField& field, const tool::Cutter& cutter, double margin_mm = 0.0);

    /// CL_tri at machine XY (x, y): -inf when no surface point is within reach.
    double at(double x, double y) const { return above(x, y, minus_inf).z; }
    /// The best face contact at (x, y) that is higher than `floor` (a known
    /// lower bound, e.g. the vertices' drop-cutter): faces that cannot beat
    /// it are skipped. z = floor and no face when none does.
    Contact above(double x, double y, double floor) const;
    /// One face's contribution at (x, y): max over the closed face within
    /// reach of h_lin - t (-inf when out of reach). Concave in (x, y).
    double face_at(const Face& f, double x, double y) const;
    /// An upper bound of max over the faces of face_at along the XY segment
    /// a-b, for the faces whose bound beats `floor` (the result is >= floor):
    /// each face's highest vertex minus t at its block's distance from the
    /// segment.
    double segment_bound(double ax, double ay, double bx, double by, double floor) const;
    /// The faces whose bound along the segment a-b (face_bound) beats
    /// `floor`, with that bound, into `out` (cleared first).
    void faces_near(double ax, double ay, double bx, double by, double floor,
                    std::vector<std::pair<Face, double>>& out) const;
    /// The same bound for one face.
    double face_bound(const Face& f, double ax, double ay, double bx, double by) const;
    /// An upper bound of max over the XY segment a-b of (max over the faces
    /// of face_at) minus the chord from z0 at a to z1 at b. Faces that cannot
    /// get more than `prune` above the chord are not bounded one by one (the
    /// result is then <= prune; -inf when no face needs a bound), and it
    /// returns as soon as one face may get more. Per block: the box bound,
    /// then the tangent bound in (q, s) (t(|q - p(s)|) is jointly convex),
    /// then per face its secants just outside either end, extended inwards
    /// (a face's contribution along a segment is concave).
    double dip(double ax, double ay, double bx, double by, double z0, double z1,
               double prune) const;

    /// One block's part of above(): the faces of the block with NW corner
    /// (r, c) (0 <= r < rows - 1, 0 <= c < cols - 1; a single-row or
    /// single-column field: its segment) that beat best.z at (x, y) raise
    /// `best`. above() is this over every block; a caller that knows which
    /// blocks can beat best.z (GridLineScan's row tables) asks only those.
    void above_block(int r, int c, double x, double y, Contact& best) const;
    /// A chord of dip(): the XY segment a-b with heights z0, z1 and the prune level.
    struct Segment {
        double ax = 0, ay = 0, bx = 0, by = 0, z0 = 0, z1 = 0, prune = 0;
        double len = 0, ex = 1, ey = 0, mx = 0, my = 0, slope = 0, low = 0;
    };
    Segment segment(double ax, double ay, double bx, double by, double z0, double z1,
                    double prune) const;
    /// One block's part of dip(): max(worst, the bound of the block's faces
    /// that can get more than seg.prune above the chord); unchanged when none
    /// can. dip() is this over every block near the segment, from -inf,
    /// stopping once the result is > prune.
    double dip_block(int r, int c, const Segment& seg, double worst) const;

    const ContactProfile& profile() const noexcept { return m_profile; }
    /// Surface height of vertex (r, c) (a non-finite height as 0).
    double height(int r, int c) const
    {
        return m_h[static_cast<std::size_t>(r) * static_cast<std::size_t>(m_cols) +
                   static_cast<std::size_t>(c)];
    }

private:
    struct Box {
        int r0, r1, c0, c1; // blocks whose NW corner is in these ranges
    };
    Box blocks_near(double x0, double y0, double x1, double y1) const;
    template <class F> void faces_of(int r, int c, const F& f) const;
    double face_local(const Face& f, double x, double y) const;
    /// The same, and with `gradient` its gradient in the axis position
    /// (gx, gy), NaN where it has none (a kink of t, the rim).
    double face_local(const Face& f, double x, double y, double& gx, double& gy,
                      bool gradient) const;
    /// face_local's solve (with the gradient); face_local keeps the last ones per thread.
    double solve_face(const Face& f, double x, double y, double& gx, double& gy) const;
    /// The (row, column) of face f's three vertices.
    void corners(const Face& f, std::array<int, 3>& rr, std::array<int, 3>& cc) const;
    /// The tangent bound: max over the faces of block (r, c) of face_at at
    /// p + s e for s in [-half, half] (e a unit vector; half = 0: at p) minus
    /// the line z_mid + z_slope s is at most the largest `corner` (NW, NE,
    /// SW, SE) plus the result; a face's, the largest of its three corners
    /// (face_tangent) plus it. +inf when the block's centre is not strictly
    /// within reach of p (no tangent there).
    double block_tangent(int r, int c, double px, double py, double ex, double ey, double half,
                         double z_mid, double z_slope, std::array<double, 4>& corner) const;
    double face_tangent(const Face& f, const std::array<double, 4>& corner) const;

    /// A lower bound of t(sqrt(d2)) for 0 <= d2 <= radius()^2, from a table
    /// of t at even steps of d2 (t is non-decreasing): the bounds' cheap t.
    double t_below(double d2) const
    {
        const double i = std::min(d2 * m_table_scale, static_cast<double>(m_t_table.size() - 1));
        return m_t_table[static_cast<std::size_t>(std::max(0.0, i))];
    }
    std::vector<double> m_t_table;
    double m_table_scale = 0.0;
    /// The distance (mm) from the axis (or a segment) beyond which no block
    /// can beat `floor`: even the field's highest vertex, less t_below there,
    /// lies under it (by 1e-9 mm or more). The whole reach for floor = -inf.
    /// A tall tool's footprint (a tapered ball's shank, a V-bit's cone) is
    /// mostly far too high to touch: the scans go no further than this.
    double reach_above(double floor) const;
    std::vector<double> m_t_rest; // per table step: min of m_t_table from it on
    double m_top = 0.0;           // the highest vertex (mm)
    const HeightField* m_field;
    std::vector<float> m_storage;
    const float* m_h = nullptr;
    int m_rows = 0, m_cols = 0;
    ContactProfile m_profile;
    double m_reach = 0.0;
    bool m_smooth = false;  // t' continuous: face gradients from the contact point
    std::uint64_t m_id = 0; // unique per constructed drop: face_local's cache key
};

} // namespace basso::morph
