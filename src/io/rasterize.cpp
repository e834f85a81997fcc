// Z-buffer scanline rasterizer. Triangles are binned into bands of rows so
// each OpenMP thread owns its rows of the z-buffer and needs no locks.
#include "basso/io/rasterize.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace basso::io {

namespace {

constexpr int band_rows = 16;
constexpr float empty_cell = -std::numeric_limits<float>::infinity();

/// A vertex in pixel space: x = column, y = row (cell centres at integers),
/// h = height along the view axis.
struct PixelVertex {
    double x, y, h;
};

struct Grid {
    int rows = 0;
    int cols = 0;
    double pixel = 1.0;
    double east0 = 0.0;  // west edge of column 0
    double north0 = 0.0; // south edge of the last row
};

struct Box {
    double e_min, e_max, n_min, n_max;
};

/// ceil() that forgives a relative roundoff of 1e-9, so that an extent of
/// exactly N pixels does not grow to N + 1.
std::int64_t ceil_count(double x)
{
    return static_cast<std::int64_t>(std::ceil(x - 1e-9 * std::max(1.0, x)));
}

void check_options(const RasterOptions& options)
{
    if (!std::isfinite(options.pixel_mm) || options.pixel_mm < 0.0)
        throw InputError("pixel", "pixel size must be a positive number of mm");
    if (options.pixel_mm == 0.0 && (options.width_px < 1 || options.width_px > max_grid_side))
        throw InputError("width", "width must be 1 to " + std::to_string(max_grid_side) +
                                      " pixels, not " + std::to_string(options.width_px));
    if (options.margin_px < 0 || options.margin_px > max_grid_side)
        throw InputError("margin",
                         "margin must be 0 to " + std::to_string(max_grid_side) + " pixels");
}

Grid plan_grid(const Box& box, const RasterOptions& options)
{
    const double width = box.e_max - box.e_min;
    const double height = box.n_max - box.n_min;
    if (!(width > 0.0))
        throw InputError("mesh", "has no extent across the view " + to_string(options.view));
    Grid grid;
    std::int64_t cols = options.width_px;
    grid.pixel = width / options.width_px;
    if (options.pixel_mm > 0.0) {
        grid.pixel = options.pixel_mm;
        const double n = width / grid.pixel;
        cols = n > 1e12 ? std::int64_t{1000000000000} : std::max<std::int64_t>(1, ceil_count(n));
    }
    const double n = height / grid.pixel;
    std::int64_t rows =
        n > 1e12 ? std::int64_t{1000000000000} : std::max<std::int64_t>(1, ceil_count(n));
    rows += 2 * std::int64_t{options.margin_px};
    cols += 2 * std::int64_t{options.margin_px};
    check_grid_size(rows, cols, "rasterize");
    grid.rows = static_cast<int>(rows);
    grid.cols = static_cast<int>(cols);
    grid.east0 = box.e_min - options.margin_px * grid.pixel;
    grid.north0 = box.n_min - options.margin_px * grid.pixel;
    return grid;
}

/// Bounding box of the mesh in picture coordinates.
Box picture_box(const Mesh& mesh, View view)
{
    const auto n = static_cast<std::int64_t>(mesh.vertices.size());
    double e_min = INFINITY, e_max = -INFINITY, n_min = INFINITY, n_max = -INFINITY;
#pragma omp parallel for reduction(min : e_min, n_min) reduction(max : e_max, n_max)
    for (std::int64_t i = 0; i < n; ++i) {
        const auto p = view_coordinates(view, mesh.vertices[static_cast<std::size_t>(i)]);
        e_min = std::min(e_min, p[0]);
        e_max = std::max(e_max, p[0]);
        n_min = std::min(n_min, p[1]);
        n_max = std::max(n_max, p[1]);
    }
    return {e_min, e_max, n_min, n_max};
}

/// Every vertex in pixel space (see PixelVertex).
std::vector<PixelVertex> to_pixels(const Mesh& mesh, View view, const Grid& grid)
{
    std::vector<PixelVertex> pixels(mesh.vertices.size());
    const auto n = static_cast<std::int64_t>(pixels.size());
#pragma omp parallel for
    for (std::int64_t i = 0; i < n; ++i) {
        const auto p = view_coordinates(view, mesh.vertices[static_cast<std::size_t>(i)]);
        pixels[static_cast<std::size_t>(i)] = {(p[0] - grid.east0) / grid.pixel - 0.5,
                                               grid.rows - 0.5 - (p[1] - grid.north0) / grid.pixel,
                                               p[2]};
    }
    return pixels;
}

/// A triangle edge with its end points in a canonical order, so the two
/// triangles sharing it compute bit-identical crossings and no cell centre
/// on the edge falls between them.
struct Edge {
    double y0, y1, x0, x1, slope;

    Edge(const PixelVertex& a, const PixelVertex& b)
    {
        const bool swap = a.y > b.y || (a.y == b.y && a.x > b.x);
        const PixelVertex& p = swap ? b : a;
        const PixelVertex& q = swap ? a : b;
        y0 = p.y, y1 = q.y, x0 = p.x, x1 = q.x;
        slope = y1 > y0 ? (x1 - x0) / (y1 - y0) : 0.0;
    }

    /// Widens [left, right] by where this edge crosses row y.
    void cross(double y, double& left, double& right) const
    {
        if (y < y0 || y > y1)
            return;
        if (y0 == y1) {
            left = std::min(left, x0);
            right = std::max(right, x1);
            return;
        }
        const double x = x0 + (y - y0) * slope;
        left = std::min(left, x);
        right = std::max(right, x);
    }
};

/// Writes the triangle's rows [r0, r1] into the z-buffer (keeping the max).
void draw_triangle(const PixelVertex& a, const PixelVertex& b, const PixelVertex& c, int r0, int r1,
                   int cols, float* zbuffer)
{
    const double ux = b.x - a.x, uy = b.y - a.y, uh = b.h - a.h;
    const double vx = c.x - a.x, vy = c.y - a.y, vh = c.h - a.h;
    const double det = ux * vy - vx * uy;
    if (det == 0.0)
        return; // seen edge-on: covers no area
    // The triangle's plane h = a.h + gx (x - a.x) + gy (y - a.y).
    const double gx = (uh * vy - vh * uy) / det;
    const double gy = (ux * vh - vx * uh) / det;
    const double h_lo = std::min({a.h, b.h, c.h});
    const double h_hi = std::max({a.h, b.h, c.h});
    const Edge edges[3] = {Edge(a, b), Edge(b, c), Edge(c, a)};
    for (int r = r0; r <= r1; ++r) {
        const double y = r;
        double left = INFINITY, right = -INFINITY;
        for (const Edge& e : edges)
            e.cross(y, left, right);
        const int c0 = std::max(0, static_cast<int>(std::ceil(left)));
        const int c1 = std::min(cols - 1, static_cast<int>(std::floor(right)));
        float* row = zbuffer + static_cast<std::size_t>(r) * static_cast<std::size_t>(cols);
        const double base = a.h + gy * (y - a.y);
        for (int col = c0; col <= c1; ++col) {
            // Clamped so a sliver's steep plane cannot shoot past its corners.
            const double h = std::clamp(base + gx * (col - a.x), h_lo, h_hi);
            const float value = static_cast<float>(h);
            if (value > row[col])
                row[col] = value;
        }
    }
}

/// Rows a triangle covers, clipped to the grid; first > last when none.
struct RowSpan {
    int first, last;
};

RowSpan row_span(const PixelVertex& a, const PixelVertex& b, const PixelVertex& c, int rows)
{
    const double lo = std::min({a.y, b.y, c.y});
    const double hi = std::max({a.y, b.y, c.y});
    if (hi < 0.0 || lo > rows - 1.0)
        return {1, 0};
    return {static_cast<int>(std::ceil(std::max(lo, 0.0))),
            static_cast<int>(std::floor(std::min(hi, rows - 1.0)))};
}

/// Triangle indices per band of band_rows rows (a counting sort).
std::vector<std::uint32_t> bin_triangles(const std::vector<RowSpan>& spans, int bands,
                                         std::vector<std::size_t>& offsets)
{
    offsets.assign(static_cast<std::size_t>(bands) + 1, 0);
    for (const RowSpan& s : spans)
        for (int b = s.first / band_rows; s.first <= s.last && b <= s.last / band_rows; ++b)
            ++offsets[static_cast<std::size_t>(b) + 1];
    for (int b = 0; b < bands; ++b)
        offsets[static_cast<std::size_t>(b) + 1] += offsets[static_cast<std::size_t>(b)];
    std::vector<std::uint32_t> bins(offsets.back());
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t t = 0; t < spans.size(); ++t) {
        const RowSpan& s = spans[t];
        for (int b = s.first / band_rows; s.first <= s.last && b <= s.last / band_rows; ++b)
            bins[fill[static_cast<std::size_t>(b)]++] = static_cast<std::uint32_t>(t);
    }
    return bins;
}

} // namespace

RasterSize raster_size(const Mesh& mesh, const RasterOptions& options)
{
    check_options(options);
    validate_mesh(mesh, "mesh");
    const Grid grid = plan_grid(picture_box(mesh, options.view), options);
    return {grid.rows, grid.cols, grid.pixel};
}

HeightField rasterize(const Mesh& mesh, const RasterOptions& options)
{
    check_options(options);
    validate_mesh(mesh, "mesh");
    const Grid grid = plan_grid(picture_box(mesh, options.view), options);
    const std::vector<PixelVertex> pixels = to_pixels(mesh, options.view, grid);
    const auto n_triangles = static_cast<std::int64_t>(mesh.triangles.size());
    std::vector<RowSpan> spans(mesh.triangles.size());
#pragma omp parallel for
    for (std::int64_t t = 0; t < n_triangles; ++t) {
        const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
        spans[static_cast<std::size_t>(t)] =
            row_span(pixels[tri[0]], pixels[tri[1]], pixels[tri[2]], grid.rows);
    }
    const int bands = (grid.rows + band_rows - 1) / band_rows;
    std::vector<std::size_t> offsets;
    const auto bins = bin_triangles(spans, bands, offsets);

    HeightField field(grid.rows, grid.cols, grid.pixel, empty_cell);
    float* zbuffer = field.heights().data();
#pragma omp parallel for schedule(dynamic, 1)
    for (int b = 0; b < bands; ++b) {
        const int band_first = b * band_rows;
        const int band_last = std::min(grid.rows - 1, band_first + band_rows - 1);
        for (std::size_t k = offsets[static_cast<std::size_t>(b)];
             k < offsets[static_cast<std::size_t>(b) + 1]; ++k) {
            const std::uint32_t t = bins[k];
            const auto& tri = mesh.triangles[t];
            draw_triangle(pixels[tri[0]], pixels[tri[1]], pixels[tri[2]],
                          std::max(spans[t].first, band_first), std::min(spans[t].last, band_last),
                          grid.cols, zbuffer);
        }
    }
    std::uint8_t* mask = field.mask().data();
    const auto cells = static_cast<std::int64_t>(field.size());
#pragma omp parallel for
    for (std::int64_t i = 0; i < cells; ++i) {
        const bool covered = zbuffer[i] != empty_cell;
        mask[i] = covered ? 1 : 0;
        zbuffer[i] = covered ? zbuffer[i] : 0.0f;
    }
    field.set_pixel_known(true);
    return field;
}

} // namespace basso::io
