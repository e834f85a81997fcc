#pragma once
// The machinery behind GridRaster (public so that tests can check its
// bounds directly; programs use GridRaster): one axis line's row maxima and winners at every cell
// centre's along-coordinate (see grid_line.hpp), the exact drop-cutter
// anywhere on the line, and rigorous bounds of how far a chord between two
// samples can leave it. The line lies at any perpendicular coordinate.
//
// On Surface::triangles the drop is max(vertices, faces), and every vertex
// is a point of a face, so chords are bounded by the faces alone
// (TriangleDrop::dip): a face's contribution along the line is concave but
// may peak inside a bracket (diagonal edges, facets), so the faces are
// bounded one by one where their block bounds beat the chord: under the
// face's highest vertex minus t at its distance, under the tangent bound, and
// under its secants just outside either end of the bracket. The heights
// still start from the row machinery (the vertices' drop), and only faces
// that can beat it are solved. Which blocks can is found from the faces' row
// tables (grid_faces.cpp: per line of vertices and bracket, a max-plus scan
// like the points' row maxima bounds every face by its vertices' drop plus
// the cutter's convexity gap over one face), so neither a height nor a
// chord bound visits the (R / pixel)^2 blocks within reach.
#include "basso/toolpath/grid_line.hpp"

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace basso::toolpath {

class GridLineScan {
public:
    static constexpr double minus_inf = -std::numeric_limits<double>::infinity();

    /// An exact drop-cutter height and the cell that gives it (p = index of
    /// the cell's row / column across the lines, a = along index); p = -1: no
    /// cell within reach, z is the floor.
    struct Hit {
        double z = minus_inf;
        int p = -1, a = -1;
        morph::TriangleDrop::Face face; ///< Surface::triangles: the face that wins, if one does
        /// z stands this far above what wins (the cell or face): at(s, lift)
        /// may place z up to `lift` above the drop-cutter, never below it.
        double lift = 0.0;
    };

    /// The line at fixed coordinate perp_mm (GridRaster::profile_at). A line
    /// on a row / column of cell centres takes its rows' offset tables from
    /// the raster's shared ones, and cheap bounds decide first what they
    /// can (the rows' chunks to scan, the faces' vertices in blocks_above).
    /// fast = false: it builds the same tables itself and decides by the
    /// exact bounds alone; every answer is the same (the tests compare the two).
    GridLineScan(const GridRaster& g, double perp_mm, bool fast = true);
    // The row tables may point into the scan's own storage: moving keeps it, copying would not.
    GridLineScan(const GridLineScan&) = delete;
    GridLineScan& operator=(const GridLineScan&) = delete;
    GridLineScan(GridLineScan&&) = default;

    /// Appends to `tables` the lift row of a row of cells dp (mm) off the
    /// line: t at every along offset k (cells) within reach, rounded down,
    /// with squared distances widened a little (row_scans' bounds need no more).
    static void add_lift_row(const GridRaster& g, double dp, detail::GridRowTables& tables);
    /// The face rows' offsets -J..J (cells) for the raster's cutter on triangles.
    static int face_offsets(const GridRaster& g);
    /// Appends to `tables` (J set) the face row of a line of vertices at
    /// offset w[1] (mm) off the line, w[0] / w[2] the offsets of the lines of
    /// vertices before / after it across (has_before / has_after: whether
    /// they exist, i.e. whether the blocks between exist). See face_tables.
    static void add_face_row(const GridRaster& g, const double w[3], bool has_before,
                             bool has_after, detail::GridRowTables& tables);

    /// Along-coordinate (mm) of along index a.
    double along(int a) const { return (a + 0.5) * m_g.m_px; }
    /// Bracket b: the stretch between along(b - 1) and along(b) (b = 0 and
    /// b = n: beyond the first / last centre). No cell's column lies inside.
    int bracket_of(double s) const;
    /// The exact drop-cutter at s (equal to DropCutter::at at that point).
    /// With lift > 0 on triangles: z is the drop-cutter or at most `lift`
    /// above it (faces that cannot beat the vertices by more are bounded,
    /// not solved), and Hit::lift says how far above what wins it stands.
    Hit at(double s, double lift = 0.0) const;
    /// A cell's contribution h - t at s; -inf out of reach (p = -1: the floor).
    double contribution(int p, int a, double s) const;
    /// The contribution at s of what wins in `h` (its face, else its cell):
    /// concave in s and <= the drop-cutter.
    double winner(const Hit& h, double s) const;
    /// Surface::triangles: an upper bound of max over [s0, s1] of every face's
    /// contribution minus the chord from (s0, z0) to (s1, z1), exact where it
    /// matters: faces that cannot get more than `prune` above the chord are
    /// not bounded one by one (the result is then <= prune). Points: -inf.
    double face_dip(double s0, double z0, double s1, double z1, double prune) const;
    /// An upper bound of max over [s0, s1] (one bracket) of drop - chord.
    double dip_bound(double s0, const Hit& h0, double s1, const Hit& h1, double prune) const;
    /// An upper bound of max over [s0, s1] of chord - drop.
    double rise_bound(double s0, const Hit& h0, double s1, const Hit& h1) const;
    Vec3 point(double s, double z) const;

private:
    const GridRaster& m_g;
    double m_perp;
    int m_p0 = 0;   // the first cell row (line index) within reach: row jj is m_p0 + jj
    int m_rows = 0; // rows within reach
    std::vector<float> m_F, m_A; // per row and centre: max (float) and winner offset
    std::vector<double> m_dperp; // per row: its cell centres' perpendicular offset from the line
    std::vector<int> m_half;     // per row: largest |k| (cells) within reach
    std::vector<const float*> m_lift; // per row: t at k = -half..half, rounded down
    detail::GridRowTables m_own;      // rows not taken from the raster's shared tables
    int m_line = -1;                  // the line's index when it lies on the grid, else -1
    bool m_fast = true;               // shared row tables; vertices ruled out by table bounds first
    /// The perpendicular offset (mm) from the line that row p's tables take.
    double table_offset(int p) const;
    std::vector<int> m_top;       // per bracket: the row with the highest bound
    std::vector<double> m_second; // per bracket: the highest bound of the other rows

    void lift_tables();
    void row_scans();
    double F(int jj, int a) const { return m_F[static_cast<std::size_t>(jj) * m_g.m_along_n + a]; }
    // (F + m_g.m_pad is an upper bound of the row's exact maximum.)
    int A(int jj, int a) const
    {
        return static_cast<int>(m_A[static_cast<std::size_t>(jj) * m_g.m_along_n + a]);
    }
    void bracket_bounds();
    /// An upper bound of row jj's contributions in bracket b (0..n; padded).
    double bound(int jj, int b) const
    {
        const int n = m_g.m_along_n;
        return std::max(b > 0 ? F(jj, b - 1) : minus_inf, b < n ? F(jj, b) : minus_inf) + m_g.m_pad;
    }
    void row_range(int jj, int b, int& lo, int& hi) const;
    void scan_row(int jj, int b, double s, Hit& best) const;
    double cell_dip(int p, int a, double s0, double s1, double z0, double slope) const;
    double point_dip(double s0, const Hit& h0, double s1, const Hit& h1, double prune) const;
    const morph::TriangleDrop* m_tri = nullptr;
    bool m_faces_cover =
        false; // triangles, and every cell a vertex of a face (>= 2 rows and columns)

    // The faces' row tables (m_faces_cover; grid_faces.cpp): per row of
    // vertices that a face within reach can have, and per bracket b (1..n-1),
    // an upper bound of every face with a vertex in that row, anywhere in the
    // bracket, as max over the row's vertices of h - K[column - b].
    void face_tables();
    /// The blocks (p0 * n + a0: lines p0, p0 + 1, along a0, a0 + 1) whose faces
    /// may beat `level` somewhere on [s0, s1] (inside bracket b), each once
    /// with an upper bound of its faces there, into `out`, highest bound first.
    /// With `chord`, the chord over [s0, s1] (level = its `low`): those whose
    /// faces may get more than its prune above it, found per vertex against
    /// the chord itself rather than its lower end.
    void blocks_above(int b, double s0, double s1, double level,
                      std::vector<std::pair<int, double>>& out,
                      const morph::TriangleDrop::Segment* chord = nullptr) const;
    /// Whether [s0, s1] lies in bracket b (1..n-1) and the face tables cover it.
    bool tabled(int b, double s0, double s1) const;
    void field_block(int block, int& r, int& c) const;
    bool m_tables = false; // the face tables are built (finite heights, faces near)
    int m_fp0 = 0;         // first line of the face tables
    int m_frows = 0;       // lines in them
    int m_J = 0;           // kernel offsets -J..J
    // Per face-table line, at offset j = -J..J: K, then the plain blocks'
    // part of K (Kp, +inf: none), the slack blocks' largest E (Es, -inf:
    // none) and min of K over offsets j..j + chunk - 1 (Krun), 2J + 1 each;
    // then for the chords over a whole bracket (blocks_above): a lower
    // bound of t (1 - 1e-12) at the vertex's distance from the bracket's
    // first and last centre (T0, T1), and Q, the most a vertex can get above
    // such a chord beyond its ends' values, for the chord's slope 0 (+inf:
    // no bound, the rim or a kink of t within the bracket's distances);
    // then K and Krun for a point at the bracket's first centre (Kc, Kcr).
    std::vector<const float*> m_face_rows;
    std::vector<float> m_FB;     // per bracket (n + 1) and face-table line: the bound
    std::vector<double> m_FBtop; // per bracket: the largest bound, padded
};

} // namespace basso::toolpath
