#include "job_stl.hpp"

#include "basso/core/error.hpp"
#include "basso/core/output_file.hpp"
#include "basso/morph/resample.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <utility>
#include <vector>

namespace basso::cli {

namespace {

using Point = std::array<float, 3>;

class StlBuffer {
public:
    void add(const Point& a, const Point& b, const Point& c)
    {
        const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const float v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        float n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                      u[0] * v[1] - u[1] * v[0]};
        const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (float& x : n)
            x = length > 0 ? x / length : 0.0f;
        put(n);
        put(a.data());
        put(b.data());
        put(c.data());
        m_bytes.push_back(0);
        m_bytes.push_back(0);
        ++m_count;
    }
    std::size_t count() const noexcept { return m_count; }
    void write(const std::filesystem::path& path) const
    {
        OutputFile file(path);
        {
            std::ofstream out(file.temp_path(), std::ios::binary);
            char header[80] = "basso relief";
            const std::uint32_t n = static_cast<std::uint32_t>(m_count);
            out.write(header, sizeof header);
            out.write(reinterpret_cast<const char*>(&n), sizeof n);
            out.write(reinterpret_cast<const char*>(m_bytes.data()),
                      static_cast<std::streamsize>(m_bytes.size()));
            if (!out)
                throw InputError(path.string(), "cannot write the STL file");
        }
        file.commit();
    }

private:
    void put(const float* v)
    {
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(v);
        m_bytes.insert(m_bytes.end(), bytes, bytes + 3 * sizeof(float));
    }
    std::vector<std::uint8_t> m_bytes;
    std::size_t m_count = 0;
};

/// The outline's cells, counter-clockwise seen from above (east along the
/// south row, north up the east column, ...), each corner once.
std::vector<std::pair<int, int>> outline(int rows, int cols)
{
    std::vector<std::pair<int, int>> ring;
    for (int c = 0; c < cols - 1; ++c)
        ring.emplace_back(rows - 1, c);
    for (int r = rows - 1; r > 0; --r)
        ring.emplace_back(r, cols - 1);
    for (int c = cols - 1; c > 0; --c)
        ring.emplace_back(0, c);
    for (int r = 0; r < rows - 1; ++r)
        ring.emplace_back(r, 0);
    return ring;
}

} // namespace

std::size_t write_relief_stl(const std::filesystem::path& path, const HeightField& relief,
                             double base_mm, int max_cells)
{
    if (!(base_mm > 0) || !std::isfinite(base_mm))
        throw InputError(path.string(), "the STL base must be thicker than 0 mm");
    HeightField field = relief;
    if (static_cast<double>(field.size()) > max_cells)
        field =
            morph::resample(relief, relief.pixel() * std::sqrt(double(relief.size()) / max_cells));
    const int rows = field.rows(), cols = field.cols();
    if (rows < 2 || cols < 2)
        throw InputError(path.string(),
                         "the relief is too small for an STL (2 x 2 cells at least)");
    float low = 0.0f;
    auto height = [&](int r, int c) {
        const float h = field.at(r, c);
        return std::isfinite(h) && field.foreground(r, c) ? h : 0.0f;
    };
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            low = std::min(low, height(r, c));
    const float bottom = static_cast<float>(low - base_mm);
    auto top = [&](int r, int c) {
        return Point{float(field.x_of(c)), float(field.y_of(r)), height(r, c)};
    };
    StlBuffer stl;
    for (int r = 0; r + 1 < rows; ++r)
        for (int c = 0; c + 1 < cols; ++c) {
            stl.add(top(r + 1, c), top(r + 1, c + 1), top(r, c + 1));
            stl.add(top(r + 1, c), top(r, c + 1), top(r, c));
        }
    const auto ring = outline(rows, cols);
    const Point centre{float(0.5 * field.width_mm()), float(0.5 * field.height_mm()), bottom};
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const auto [ra, ca] = ring[i];
        const auto [rb, cb] = ring[(i + 1) % ring.size()];
        const Point a = top(ra, ca), b = top(rb, cb);
        const Point a_low{a[0], a[1], bottom}, b_low{b[0], b[1], bottom};
        stl.add(a, a_low, b_low);
        stl.add(a, b_low, b);
        stl.add(centre, b_low, a_low);
    }
    stl.write(path);
    return stl.count();
}

} // namespace basso::cli
