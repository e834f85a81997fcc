#pragma once
/// RestRegion: a per-cell mask on a relief's grid (row 0 north, cell (r, c)
/// centred at X = (c + 0.5) * pixel, Y = (rows - r - 0.5) * pixel), the cells
/// a rest finishing operation cuts (rest.hpp builds it).
#include <cstddef>
#include <utility>
#include <vector>

namespace basso::toolpath {

class RestRegion {
public:
    RestRegion() = default;
    /// `cells`: rows * cols entries, row-major, non-zero = in the region.
    /// Throws InputError("rest", ...) when the sizes disagree or pixel <= 0.
    RestRegion(int rows, int cols, double pixel_mm, std::vector<unsigned char> cells);

    int rows() const noexcept { return m_rows; }
    int cols() const noexcept { return m_cols; }
    double pixel() const noexcept { return m_pixel; }
    const std::vector<unsigned char>& cells() const noexcept { return m_cells; }
    bool cell(int r, int c) const noexcept
    {
        return m_cells[static_cast<std::size_t>(r) * static_cast<std::size_t>(m_cols) +
                       static_cast<std::size_t>(c)] != 0;
    }
    /// Cells in the region.
    std::size_t count() const noexcept;
    bool empty() const noexcept { return count() == 0; }

    /// Whether the cell under machine XY (x, y) is in the region (false off the grid).
    bool inside(double x, double y) const noexcept;

    /// Parameter intervals [t0, t1] (mm) of the line o + t d (|d| = 1), t in
    /// [t_min, t_max], that run through region cells, in increasing order:
    /// the cells the line crosses (on a cell edge, the cell north / east of
    /// it), exactly where it enters and leaves them. Touches shorter than
    /// 1e-6 mm (a corner) are left out.
    std::vector<std::pair<double, double>> clip(double ox, double oy, double dx, double dy,
                                                double t_min, double t_max) const;

    /// The region grown by `margin_mm`: every cell whose centre lies within
    /// margin_mm (Euclidean, on cell centres) of a region cell's centre.
    /// Exact squared distance transform, O(rows * cols).
    RestRegion grown(double margin_mm) const;

private:
    int m_rows = 0, m_cols = 0;
    double m_pixel = 1.0;
    std::vector<unsigned char> m_cells;
};

/// The region's 8-connected pieces sorted by the way a raster crosses them
/// in fewer, longer runs: `along_rows` holds each piece with no more runs of
/// cells along its rows than along its columns (an X raster suits it),
/// `along_cols` the others (a Y raster). Together they are the region, cell
/// for cell.
struct RestSplit {
    RestRegion along_rows, along_cols;
};
RestSplit split_by_runs(const RestRegion& region);

/// The region with its short gaps along rows (`along_rows`) or columns
/// closed: the cells between two region cells of one row (column) join it
/// when there are at most max_gap_mm / pixel of them. A raster along that
/// axis then cuts on over those gaps, at the drop-cutter, instead of
/// stopping and linking (rest finishing: bridge_gaps' job, on the grid).
RestRegion close_gaps(const RestRegion& region, bool along_rows, double max_gap_mm);

} // namespace basso::toolpath
