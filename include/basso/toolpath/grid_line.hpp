#pragma once
/// Fast exact drop-cutter profiles along axis lines: an X raster line at any
/// Y (on a row of cell centres or between rows), or a Y raster line at any X.
///
/// Why it is fast and still exact: along such a line, a cell q contributes
/// f_q(s) = h(q) - t(|q - p(s)|), concave in the line coordinate s with its
/// maximum at q's own column (t is convex and non-decreasing in the distance
/// for every cutter basso knows, and the distance to q is convex in s at any
/// perpendicular offset). For one row of cells, two contributions therefore
/// cross at most once, so the cell that wins in that row moves
/// monotonically with s: between two neighbouring cell centres s0 < s1 it
/// lies between the winners at s0 and s1. The winners and row maxima at
/// every cell centre come from one vectorised scan per line over the rows
/// within the cutter's reach (cost: line length times footprint); an exact
/// height anywhere on the line then scans only those few cells per row, and
/// only the rows whose maxima at s0, s1 can still win. Every height equals
/// DropCutter::at at the same XY (same cells, same arithmetic).
///
/// Between two cell centres no cell's maximum lies strictly inside, so each
/// contribution is monotone there and drop(s) <= max(drop(s0), drop(s1)):
/// DropCutter::segment_bound is exactly that maximum, and a chord whose ends
/// differ by at most the allowed dip cannot dip further.
#include "basso/toolpath/drop_cutter.hpp"
#include "basso/toolpath/profile.hpp"

#include <vector>

namespace basso::toolpath {

enum class GridAxis { x, y };

class GridRaster {
public:
    /// Lines along `axis` over the drop-cutter's relief (kept by reference:
    /// both must outlive this). Axis::y keeps a transposed copy of the
    /// heights (4 bytes per cell) so both directions scan memory in order.
    GridRaster(const DropCutter& drop, GridAxis axis);

    /// Number of grid lines: rows for Axis::x, columns for Axis::y.
    int lines() const noexcept { return m_perp_n; }
    /// The fixed coordinate (mm) of line i: Y of row i (Axis::x) or X of
    /// column i (Axis::y), the cell-centre formulas of HeightField.
    double line_coord(int i) const noexcept;

    /// The profile of the line at fixed coordinate `perp_mm` (Y for Axis::x,
    /// X for Axis::y; any value, on a row / column of cell centres or not)
    /// from along-coordinate s_from to s_to (mm; X for Axis::x, Y for
    /// Axis::y; either order): the points drop_profile would give (same
    /// ProfileParams meaning), z exact at every point (on triangles with
    /// params.lift_mm > 0: exact or at most lift_mm above, never below), in
    /// order from s_from to s_to. Samples at both ends and at the along-coordinate of every
    /// cell centre in between, bisected where the chord might leave the
    /// bounds. Cost: the line's length times the cutter's footprint in cells.
    std::vector<Vec3> profile_at(double perp_mm, double s_from, double s_to,
                                 const ProfileParams& params) const;
    /// profile_at(line_coord(i), ...): line i of cell centres.
    std::vector<Vec3> profile(int i, double s_from, double s_to, const ProfileParams& params) const
    {
        return profile_at(line_coord(i), s_from, s_to, params);
    }

    const DropCutter& drop() const noexcept { return m_drop; }
    GridAxis axis() const noexcept { return m_axis; }

private:
    friend class GridLineScan;
    const DropCutter& m_drop;
    GridAxis m_axis;
    int m_along_n = 0; // cells along a line
    int m_perp_n = 0;  // lines
    double m_px = 1.0;
    std::vector<float> m_transposed; // Axis::y: column c is row c here, north last
    const float* m_data = nullptr;   // line i's cells at m_data + i * m_along_n
    double m_pad = 0.0;              // float rounding of a row maximum, at most (mm)
    /// Per line, the highest cell of each run of chunk cells (the faces' row
    /// tables skip a run whose highest cell cannot pass).
    static constexpr int chunk = 8;
    int m_chunks = 0; // runs per line
    std::vector<float> m_chunk_max;
    bool m_finite = true; // every height finite (the faces' row tables need it)
    double perp_of(int i) const noexcept;
};

} // namespace basso::toolpath
