#pragma once
/// Fast exact drop-cutter profiles along grid lines: an X raster line on a
/// row of cell centres, or a Y raster line on a column.
///
/// Why it is fast and still exact: along such a line, a cell q contributes
/// f_q(s) = h(q) - t(|q - p(s)|), concave in the line coordinate s with its
/// maximum at q's own column (t is convex and non-decreasing in the distance
/// for every cutter basso knows). For one row offset j of cells, two
/// contributions therefore cross at most once, so the cell that wins in that
/// row moves monotonically with s: between two neighbouring cell centres
/// s0 < s1 it lies between the winners at s0 and s1. The winners and row
/// maxima at every cell centre come from one vectorised scan per line; an
/// exact height anywhere on the line then scans only those few cells per
/// row, and only the rows whose maxima at s0, s1 can still win. Every
/// height equals DropCutter::at at the same XY (same cells, same arithmetic).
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

    /// The profile of line i from along-coordinate s_from to s_to (mm; X for
    /// Axis::x, Y for Axis::y; either order): the points drop_profile would
    /// give (same ProfileParams meaning), z exact at every point, in order
    /// from s_from to s_to. Samples at both ends and every cell centre in
    /// between, bisected where the chord might leave the bounds.
    std::vector<Vec3> profile(int i, double s_from, double s_to, const ProfileParams& params) const;

    const DropCutter& drop() const noexcept { return m_drop; }
    GridAxis axis() const noexcept { return m_axis; }

private:
    friend class GridLineScan;
    const DropCutter& m_drop;
    GridAxis m_axis;
    int m_along_n = 0; // cells along a line
    int m_perp_n = 0;  // lines
    int m_reach = 0;   // largest row offset (cells) within reach
    double m_px = 1.0;
    std::vector<float> m_transposed;        // Axis::y: column c is row c here, north last
    const float* m_data = nullptr;          // line i's cells at m_data + i * m_along_n
    std::vector<int> m_half;                // per |j|: largest |k| within reach (cells)
    std::vector<std::vector<float>> m_lift; // per |j|: t at k = -half..half, rounded down
    double m_pad = 0.0;                     // float rounding of a row maximum, at most (mm)
    double perp_of(int i) const noexcept;
};

} // namespace basso::toolpath
