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

#include <cstddef>
#include <vector>

namespace basso::toolpath {

enum class GridAxis { x, y };

namespace detail {

/// The tables of a grid line's rows that depend only on each row's
/// perpendicular offset from the line, the pixel and the cutter (see
/// GridLineScan): per row of cells t at each along offset in reach, and per
/// line of vertices the faces' kernels K, Kp, Es, Krun, the chord bounds'
/// T0, T1, Q and the centre kernels Kc, Kcr. Rows are appended
/// by GridLineScan::add_lift_row / add_face_row and looked up by index.
struct GridRowTables {
    std::vector<int> half;            ///< per lift row: the largest |k| (cells) within reach
    std::vector<std::size_t> lift_at; ///< per lift row: where its t(k = -half..half) start
    std::vector<float> lift;
    int J = 0; ///< face rows: offsets -J..J
    /// Arrays per face row, 2J + 1 floats each: K, Kp, Es, Krun, T0, T1, Q, Kc, Kcr.
    static constexpr int face_arrays = 9;
    std::vector<float> faces;

    const float* lift_row(std::size_t i) const { return lift.data() + lift_at[i]; }
    const float* face_row(std::size_t i) const
    {
        return faces.data() + i * face_arrays * static_cast<std::size_t>(2 * J + 1);
    }
};

} // namespace detail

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
    /// The line index i whose coordinate is exactly perp_mm, else -1.
    int line_at(double perp_mm) const noexcept;
    /// Row p's perpendicular offset (mm) from line i, as the tables of a
    /// line on the grid take it: from k = p - i alone, the same for every
    /// line. perp_of(p) - perp_of(i) differs from it by rounding only, ~1e-14
    /// mm, far inside the tables' widening (1e-12 of each distance or more).
    double grid_offset(int k) const noexcept { return (m_axis == GridAxis::x ? -k : k) * m_px; }
    /// Lines on the grid share their rows' tables: lift row and face row
    /// k + m_grid_k of m_grid_rows serve every row k = p - i cells across
    /// (|k| <= m_grid_k) of every line i; built once by the constructor.
    int m_grid_k = 0;
    detail::GridRowTables m_grid_rows;
    void grid_tables();
    /// Triangles: a lower bound of the faces' rounded-down t at a vertex
    /// d2 (mm^2, squared) from the axis, t(d) (1 - 1e-12) - 1e-12 with d =
    /// sqrt(d2) (1 - 1e-12) as GridLineScan::blocks_above takes it, from a
    /// table at even steps of d2: rules out most vertices without a sqrt.
    double face_t_floor(double d2) const
    {
        const double i = std::min(d2 * m_t_floor_scale, static_cast<double>(m_t_floor.size() - 1));
        return m_t_floor[static_cast<std::size_t>(std::max(0.0, i))];
    }
    std::vector<double> m_t_floor;
    double m_t_floor_scale = 0.0;
};

} // namespace basso::toolpath
