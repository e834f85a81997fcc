#include "basso/toolpath/rest_region.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basso::toolpath {

RestRegion::RestRegion(int rows, int cols, double pixel_mm, std::vector<unsigned char> cells)
    : m_rows(rows), m_cols(cols), m_pixel(pixel_mm), m_cells(std::move(cells))
{
    if (rows < 0 || cols < 0 ||
        m_cells.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols))
        throw InputError("rest", "the region's cells do not match its grid");
    if (!(pixel_mm > 0) || !std::isfinite(pixel_mm))
        throw InputError("rest", "the region's pixel must be > 0");
}

std::size_t RestRegion::count() const noexcept
{
    return static_cast<std::size_t>(
        std::count_if(m_cells.begin(), m_cells.end(), [](unsigned char v) { return v != 0; }));
}

bool RestRegion::inside(double x, double y) const noexcept
{
    const double c = std::floor(x / m_pixel), j = std::floor(y / m_pixel);
    if (!(c >= 0 && c < m_cols && j >= 0 && j < m_rows))
        return false;
    return cell(m_rows - 1 - static_cast<int>(j), static_cast<int>(c));
}

std::vector<std::pair<double, double>> RestRegion::clip(double ox, double oy, double dx, double dy,
                                                        double t_min, double t_max) const
{
    // Cell by cell along the line (a DDA): each step ends where x or y
    // crosses the next cell edge, so the intervals are exact.
    std::vector<std::pair<double, double>> out;
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double nudge = 1e-9 * std::max(1.0, m_pixel);
    double t = t_min;
    while (t < t_max) {
        const double x = ox + (t + nudge) * dx, y = oy + (t + nudge) * dy;
        const double c = std::floor(x / m_pixel), j = std::floor(y / m_pixel);
        const double tx = dx > 0   ? ((c + 1) * m_pixel - ox) / dx
                          : dx < 0 ? (c * m_pixel - ox) / dx
                                   : inf;
        const double ty = dy > 0   ? ((j + 1) * m_pixel - oy) / dy
                          : dy < 0 ? (j * m_pixel - oy) / dy
                                   : inf;
        double next = std::min({tx, ty, t_max});
        if (!(next > t + nudge)) // rounding at an edge: step over it
            next = std::min(t + 2 * nudge, t_max);
        const bool in = c >= 0 && c < m_cols && j >= 0 && j < m_rows &&
                        cell(m_rows - 1 - static_cast<int>(j), static_cast<int>(c));
        if (in) {
            if (!out.empty() && out.back().second >= t - nudge)
                out.back().second = next;
            else
                out.emplace_back(t, next);
        }
        t = next;
    }
    std::erase_if(out, [](const auto& s) { return s.second - s.first < 1e-6; });
    return out;
}

RestSplit split_by_runs(const RestRegion& region)
{
    const int rows = region.rows(), cols = region.cols();
    const std::vector<unsigned char>& cells = region.cells();
    const auto at = [&](int r, int c) {
        return static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
               static_cast<std::size_t>(c);
    };
    // Label the 8-connected pieces (a stack, no recursion).
    std::vector<int> label(cells.size(), -1);
    std::vector<long> row_runs, col_runs;
    std::vector<std::pair<int, int>> stack;
    for (int r0 = 0; r0 < rows; ++r0)
        for (int c0 = 0; c0 < cols; ++c0) {
            if (!cells[at(r0, c0)] || label[at(r0, c0)] >= 0)
                continue;
            const int id = static_cast<int>(row_runs.size());
            row_runs.push_back(0);
            col_runs.push_back(0);
            label[at(r0, c0)] = id;
            stack.assign(1, {r0, c0});
            while (!stack.empty()) {
                const auto [r, c] = stack.back();
                stack.pop_back();
                for (int dr = -1; dr <= 1; ++dr)
                    for (int dc = -1; dc <= 1; ++dc) {
                        const int rr = r + dr, cc = c + dc;
                        if (rr < 0 || cc < 0 || rr >= rows || cc >= cols || !cells[at(rr, cc)] ||
                            label[at(rr, cc)] >= 0)
                            continue;
                        label[at(rr, cc)] = id;
                        stack.emplace_back(rr, cc);
                    }
            }
        }
    // A run starts at a cell whose neighbour before it (west / north) is not in the piece.
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int id = label[at(r, c)];
            if (id < 0)
                continue;
            row_runs[static_cast<std::size_t>(id)] += c == 0 || label[at(r, c - 1)] != id;
            col_runs[static_cast<std::size_t>(id)] += r == 0 || label[at(r - 1, c)] != id;
        }
    std::vector<unsigned char> a(cells.size(), 0), b(cells.size(), 0);
    for (std::size_t i = 0; i < cells.size(); ++i)
        if (label[i] >= 0) {
            const auto id = static_cast<std::size_t>(label[i]);
            (row_runs[id] <= col_runs[id] ? a : b)[i] = 1;
        }
    return {RestRegion(rows, cols, region.pixel(), std::move(a)),
            RestRegion(rows, cols, region.pixel(), std::move(b))};
}

RestRegion close_gaps(const RestRegion& region, bool along_rows, double max_gap_mm)
{
    const int rows = region.rows(), cols = region.cols();
    const int lines = along_rows ? rows : cols, length = along_rows ? cols : rows;
    const auto gap = static_cast<long>(std::floor(std::max(0.0, max_gap_mm) / region.pixel()));
    std::vector<unsigned char> out = region.cells();
    const auto at = [&](int line, int k) {
        return along_rows ? static_cast<std::size_t>(line) * static_cast<std::size_t>(cols) +
                                static_cast<std::size_t>(k)
                          : static_cast<std::size_t>(k) * static_cast<std::size_t>(cols) +
                                static_cast<std::size_t>(line);
    };
    for (int line = 0; line < lines; ++line) {
        int last = -1; // the last region cell seen on this line
        for (int k = 0; k < length; ++k) {
            if (!region.cells()[at(line, k)])
                continue;
            if (last >= 0 && k - last - 1 <= gap)
                for (int j = last + 1; j < k; ++j)
                    out[at(line, j)] = 1;
            last = k;
        }
    }
    return RestRegion(rows, cols, region.pixel(), std::move(out));
}

namespace {

/// Felzenszwalb-Huttenlocher: d[q] = min_p f[p] + (q - p)^2 over one line.
void distance_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                 std::vector<double>& z)
{
    const int n = static_cast<int>(f.size());
    constexpr double inf = std::numeric_limits<double>::infinity();
    int k = -1;
    for (int q = 0; q < n; ++q) {
        if (!std::isfinite(f[static_cast<std::size_t>(q)]))
            continue;
        double s = -inf;
        while (k >= 0) {
            const int p = v[static_cast<std::size_t>(k)];
            s = ((f[static_cast<std::size_t>(q)] + double(q) * q) -
                 (f[static_cast<std::size_t>(p)] + double(p) * p)) /
                (2.0 * (q - p));
            if (s > z[static_cast<std::size_t>(k)])
                break;
            --k;
        }
        ++k;
        v[static_cast<std::size_t>(k)] = q;
        z[static_cast<std::size_t>(k)] = k == 0 ? -inf : s;
    }
    if (k < 0) {
        std::fill(d.begin(), d.end(), inf);
        return;
    }
    int j = 0;
    for (int q = 0; q < n; ++q) {
        while (j < k && z[static_cast<std::size_t>(j) + 1] < q)
            ++j;
        const int p = v[static_cast<std::size_t>(j)];
        d[static_cast<std::size_t>(q)] = f[static_cast<std::size_t>(p)] + double(q - p) * (q - p);
    }
}

} // namespace

RestRegion RestRegion::grown(double margin_mm) const
{
    const double m = std::max(0.0, margin_mm) / m_pixel;
    const double limit = m * m + 1e-9; // squared distances are whole numbers of cells
    if (m < 1.0 || m_cells.empty())
        return *this;
    constexpr double inf = std::numeric_limits<double>::infinity();
    const auto rows = static_cast<std::size_t>(m_rows), cols = static_cast<std::size_t>(m_cols);
    std::vector<double> dist(m_cells.size());
    for (std::size_t i = 0; i < m_cells.size(); ++i)
        dist[i] = m_cells[i] ? 0.0 : inf;
    const std::size_t longest = std::max(rows, cols);
    std::vector<double> f(rows), d(rows), z(longest + 1);
    std::vector<int> v(longest);
    for (std::size_t c = 0; c < cols; ++c) { // columns first, then rows of those
        for (std::size_t r = 0; r < rows; ++r)
            f[r] = dist[r * cols + c];
        distance_1d(f, d, v, z);
        for (std::size_t r = 0; r < rows; ++r)
            dist[r * cols + c] = d[r];
    }
    f.resize(cols);
    d.resize(cols);
    std::vector<unsigned char> out(m_cells.size());
    for (std::size_t r = 0; r < rows; ++r) {
        std::copy_n(dist.begin() + static_cast<std::ptrdiff_t>(r * cols), cols, f.begin());
        distance_1d(f, d, v, z);
        for (std::size_t c = 0; c < cols; ++c)
            out[r * cols + c] = d[c] <= limit ? 1 : 0;
    }
    return RestRegion(m_rows, m_cols, m_pixel, std::move(out));
}

} // namespace basso::toolpath
