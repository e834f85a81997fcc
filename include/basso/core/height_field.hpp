#pragma once
/// HeightField: the grid every basso module passes along.
///
/// Row-major float32 heights, row 0 is the top (north) row, column 0 the west
/// column. Square pixels of `pixel()` mm. An explicit foreground mask: a
/// background cell holds no material of the model (conventionally stored as
/// 0); where an algorithm needs a surface there (morph: the floor the relief
/// stands on) it uses the stored height, a non-finite one as 0.
/// Cell (r, c) of an H-row grid has its centre at
///   X = (c + 0.5) * pixel,  Y = (H - r - 0.5) * pixel   (ARCHITECTURE.md).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace basso {

/// Largest grid basso accepts: 30000 cells a side and 1e9 cells in all.
constexpr int max_grid_side = 30000;
constexpr std::int64_t max_grid_cells = 1000000000;

/// Throws InputError(source, "size", ...) unless 1 <= rows, cols <= max_grid_side
/// and rows * cols <= max_grid_cells.
void check_grid_size(std::int64_t rows, std::int64_t cols, const std::string& source);

class HeightField {
public:
    HeightField() = default;
    /// rows x cols cells, all foreground, every height `fill`; pixel in mm.
    /// Throws InputError if the size is outside check_grid_size or pixel <= 0.
    HeightField(int rows, int cols, double pixel_mm = 1.0, float fill = 0.0f);

    int rows() const noexcept { return m_rows; }
    int cols() const noexcept { return m_cols; }
    std::size_t size() const noexcept { return m_heights.size(); }
    bool empty() const noexcept { return m_heights.empty(); }

    /// Size of one square cell in mm.
    double pixel() const noexcept { return m_pixel; }
    void set_pixel(double pixel_mm);
    /// False while the pixel size is a default (e.g. a PNG or PFM with no
    /// physical size); true once a file or the user stated it.
    bool pixel_known() const noexcept { return m_pixel_known; }
    void set_pixel_known(bool known) noexcept { m_pixel_known = known; }

    std::size_t index(int r, int c) const noexcept
    {
        return static_cast<std::size_t>(r) * static_cast<std::size_t>(m_cols) +
               static_cast<std::size_t>(c);
    }
    float& at(int r, int c) noexcept { return m_heights[index(r, c)]; }
    float at(int r, int c) const noexcept { return m_heights[index(r, c)]; }
    bool foreground(int r, int c) const noexcept { return m_mask[index(r, c)] != 0; }
    void set_foreground(int r, int c, bool is_foreground) noexcept
    {
        m_mask[index(r, c)] = is_foreground ? 1 : 0;
    }

    /// Raw row-major storage (size() entries each).
    std::vector<float>& heights() noexcept { return m_heights; }
    const std::vector<float>& heights() const noexcept { return m_heights; }
    /// 1 = foreground, 0 = background.
    std::vector<std::uint8_t>& mask() noexcept { return m_mask; }
    const std::vector<std::uint8_t>& mask() const noexcept { return m_mask; }

    /// Physical extent in mm.
    double width_mm() const noexcept { return m_cols * m_pixel; }
    double height_mm() const noexcept { return m_rows * m_pixel; }
    /// Centre of cell (r, c) in machine coordinates (mm).
    double x_of(int c) const noexcept { return (c + 0.5) * m_pixel; }
    double y_of(int r) const noexcept { return (m_rows - r - 0.5) * m_pixel; }

    std::size_t foreground_count() const noexcept;
    /// Minimum and maximum height over the foreground; {0, 0} if there is none.
    struct Range {
        float min = 0.0f;
        float max = 0.0f;
        float span() const noexcept { return max - min; }
    };
    Range foreground_range() const noexcept;

    /// Sets every background height to `value` (0 by convention).
    void clear_background(float value = 0.0f) noexcept;

private:
    int m_rows = 0;
    int m_cols = 0;
    double m_pixel = 1.0;
    bool m_pixel_known = false;
    std::vector<float> m_heights;
    std::vector<std::uint8_t> m_mask;
};

} // namespace basso
