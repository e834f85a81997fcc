#include "basso/relief/detail.hpp"

#include "basso/core/error.hpp"
#include "basso/relief/filters.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace basso::relief {

namespace {

constexpr double model_width_px = 640.0;
constexpr double highpass_sigma_px = 4.0;
constexpr double window_sigma_px = 3.0;
constexpr double erosion_px = 12.0;
constexpr double median_slope = 0.5;

using Grid = std::vector<float>;
using Mask = std::vector<std::uint8_t>;

double median(std::vector<double> values)
{
    if (values.empty())
        return 0.0;
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

/// Slope (dz/dx, dz/dy; y north = row up) at (r, c): central differences
/// between silhouette cells, one-sided where a neighbour is outside.
void slope_at(const Grid& h, const Mask& m, int rows, int cols, double pixel, int r, int c,
              double& zx, double& zy)
{
    auto in = [&](int rr, int cc) {
        return rr >= 0 && cc >= 0 && rr < rows && cc < cols &&
               m[static_cast<std::size_t>(rr) * cols + cc];
    };
    auto z = [&](int rr, int cc) { return double(h[static_cast<std::size_t>(rr) * cols + cc]); };
    auto diff = [&](int r0, int c0, int r1, int c1) {
        // (cell 1 - cell 0) per pixel step, over the cells that exist.
        const bool a = in(r0, c0), b = in(r1, c1);
        if (a && b)
            return (z(r1, c1) - z(r0, c0)) / (2.0 * pixel);
        if (b)
            return (z(r1, c1) - z(r, c)) / pixel;
        if (a)
            return (z(r, c) - z(r0, c0)) / pixel;
        return 0.0;
    };
    zx = diff(r, c - 1, r, c + 1);
    zy = diff(r + 1, c, r - 1, c); // row r - 1 is north
}

/// Lambert shading with slopes times e, light from the upper left.
Grid shading(const Grid& h, const Mask& m, int rows, int cols, double pixel, double e)
{
    const double l = 1.0 / std::sqrt(3.0);
    Grid s(h.size(), 0.0f);
#pragma omp parallel for schedule(dynamic, 8)
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const std::size_t i = static_cast<std::size_t>(r) * cols + c;
            if (!m[i])
                continue;
            double zx, zy;
            slope_at(h, m, rows, cols, pixel, r, c, zx, zy);
            const double nx = -e * zx, ny = -e * zy;
            const double dot = (-nx + ny + 1.0) * l / std::sqrt(nx * nx + ny * ny + 1.0);
            s[i] = static_cast<float>(std::max(0.0, dot));
        }
    return s;
}

void blur(Grid& g, const Mask& m, int rows, int cols, double sigma)
{
    const std::span<float> field(g);
    masked_blur(std::span<const std::span<float>>(&field, 1), m, rows, cols, sigma);
}

/// Shading minus its blur.
Grid high_pass(const Grid& shade, const Mask& m, int rows, int cols, double sigma)
{
    Grid low = shade;
    blur(low, m, rows, cols, sigma);
    Grid out(shade.size());
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = shade[i] - low[i];
    return out;
}

Grid product(const Grid& a, const Grid& b)
{
    Grid out(a.size());
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = a[i] * b[i];
    return out;
}

/// The silhouette eroded by a disc of `radius` cells (the grid's outside
/// counts as background).
Mask eroded(const Mask& m, int rows, int cols, double radius)
{
    // Per row, the distance (cells) to the nearest background cell in it.
    std::vector<int> run(m.size());
    for (int r = 0; r < rows; ++r) {
        const std::size_t base = static_cast<std::size_t>(r) * cols;
        int d = 0;
        for (int c = 0; c < cols; ++c) {
            d = m[base + c] ? d + 1 : 0;
            run[base + c] = d;
        }
        d = 0;
        for (int c = cols - 1; c >= 0; --c) {
            d = m[base + c] ? d + 1 : 0;
            run[base + c] = std::min(run[base + c], d);
        }
    }
    // A cell survives when every background cell is farther than radius:
    // in row r + dy the nearest lies run - 1 columns away (or more).
    const int reach = static_cast<int>(std::floor(radius));
    Mask out(m.size(), 0);
#pragma omp parallel for schedule(dynamic, 8)
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            bool keep = m[static_cast<std::size_t>(r) * cols + c] != 0;
            for (int dy = -reach; keep && dy <= reach; ++dy) {
                const int rr = r + dy;
                if (rr < 0 || rr >= rows) {
                    keep = false;
                    break;
                }
                const double dx2 = radius * radius - double(dy) * dy;
                const int gap =
                    run[static_cast<std::size_t>(rr) * cols + c]; // background at gap cells
                keep = double(gap) * gap > dx2;
            }
            out[static_cast<std::size_t>(r) * cols + c] = keep ? 1 : 0;
        }
    return out;
}

/// Columns of the source's silhouette (0: none).
int model_width(const HeightField& source)
{
    int c_lo = source.cols(), c_hi = -1;
#pragma omp parallel for schedule(static) reduction(min : c_lo) reduction(max : c_hi)
    for (int r = 0; r < source.rows(); ++r)
        for (int c = 0; c < source.cols(); ++c)
            if (source.foreground(r, c)) {
                c_lo = std::min(c_lo, c);
                c_hi = std::max(c_hi, c);
            }
    return std::max(0, c_hi - c_lo + 1);
}

/// `field` averaged over blocks of `factor` x `factor` cells (a block's
/// cells are those whose index divided by factor rounds down to it), over
/// the silhouette's cells only; a block is in the silhouette when at least
/// half its cells are.
HeightField downsampled(const HeightField& field, const Mask& silhouette, double factor)
{
    const int rows = static_cast<int>(std::ceil(field.rows() / factor));
    const int cols = static_cast<int>(std::ceil(field.cols() / factor));
    std::vector<double> sum(static_cast<std::size_t>(rows) * cols, 0.0);
    std::vector<int> inside(sum.size(), 0), all(sum.size(), 0);
    std::vector<int> block_col(static_cast<std::size_t>(field.cols()));
    for (int c = 0; c < field.cols(); ++c)
        block_col[static_cast<std::size_t>(c)] = std::min(cols - 1, static_cast<int>(c / factor));
    // The rows of block row R, [first[R], first[R + 1]): consecutive, since
    // the block row grows with r. A block row per thread, each sum taken in
    // the serial order.
    std::vector<int> first(static_cast<std::size_t>(rows) + 1, field.rows());
    for (int r = field.rows() - 1; r >= 0; --r)
        first[static_cast<std::size_t>(std::min(rows - 1, static_cast<int>(r / factor)))] = r;
    for (int R = rows - 1; R >= 0; --R)
        first[static_cast<std::size_t>(R)] =
            std::min(first[static_cast<std::size_t>(R)], first[static_cast<std::size_t>(R) + 1]);
#pragma omp parallel for schedule(dynamic, 4)
    for (int R = 0; R < rows; ++R)
        for (int r = first[static_cast<std::size_t>(R)]; r < first[static_cast<std::size_t>(R) + 1];
             ++r)
            for (int c = 0; c < field.cols(); ++c) {
                const std::size_t o =
                    static_cast<std::size_t>(R) * cols +
                    static_cast<std::size_t>(block_col[static_cast<std::size_t>(c)]);
                ++all[o];
                if (silhouette[field.index(r, c)]) {
                    sum[o] += field.at(r, c);
                    ++inside[o];
                }
            }
    HeightField out(rows, cols, field.pixel() * factor, 0.0f);
    for (std::size_t o = 0; o < sum.size(); ++o) {
        const bool in = inside[o] > 0 && 2 * inside[o] >= all[o];
        out.heights()[o] = in ? static_cast<float>(sum[o] / inside[o]) : 0.0f;
        out.mask()[o] = in ? 1 : 0;
    }
    return out;
}

DetailMeasure measure_on_grid(const HeightField& surface, const HeightField& source);

} // namespace

DetailMeasure measure_detail(const HeightField& surface, const HeightField& source)
{
    if (surface.rows() != source.rows() || surface.cols() != source.cols() ||
        std::fabs(surface.pixel() - source.pixel()) > 1e-9 * source.pixel())
        throw InputError("detail measure", "the surface and its source are on different grids");
    // A model wider than 640 cells is measured on the 640 px model's grid:
    // the same numbers at any resolution, in a time that does not grow with it.
    const double scale = model_width(source) / model_width_px;
    if (scale <= 1.0)
        return measure_on_grid(surface, source);
    DetailMeasure out = measure_on_grid(downsampled(surface, source.mask(), scale),
                                        downsampled(source, source.mask(), scale));
    out.scale = scale;
    return out;
}

namespace {

DetailMeasure measure_on_grid(const HeightField& surface, const HeightField& source)
{
    const int rows = source.rows(), cols = source.cols();
    const double pixel = source.pixel();
    const Mask& mask = source.mask();
    DetailMeasure out;

    // The model's width (silhouette columns) and the heights' ranges.
    int c_lo = cols, c_hi = -1;
    double s_lo = INFINITY, s_hi = -INFINITY, d_lo = INFINITY, d_hi = -INFINITY;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            if (!source.foreground(r, c))
                continue;
            c_lo = std::min(c_lo, c);
            c_hi = std::max(c_hi, c);
            s_lo = std::min(s_lo, double(surface.at(r, c)));
            s_hi = std::max(s_hi, double(surface.at(r, c)));
            d_lo = std::min(d_lo, double(source.at(r, c)));
            d_hi = std::max(d_hi, double(source.at(r, c)));
        }
    if (c_hi < c_lo)
        return out;
    out.scale = std::max(1.0, double(c_hi - c_lo + 1)) / model_width_px;
    const Mask inner = eroded(mask, rows, cols, erosion_px * out.scale);

    Grid surf(surface.size(), 0.0f), linear(surface.size(), 0.0f);
    const double k = d_hi > d_lo ? (s_hi - s_lo) / (d_hi - d_lo) : 0.0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i])
            continue;
        surf[i] = surface.heights()[i];
        linear[i] = static_cast<float>(s_lo + k * (double(source.heights()[i]) - d_lo));
    }

    // One exaggeration for both: the linear relief's median slope becomes 0.5.
    std::vector<double> slopes;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            if (inner[static_cast<std::size_t>(r) * cols + c]) {
                double zx, zy;
                slope_at(linear, mask, rows, cols, pixel, r, c, zx, zy);
                slopes.push_back(std::hypot(zx, zy));
            }
    if (slopes.empty())
        return out;
    const double typical = median(slopes);
    const double e = typical > 0.0 ? median_slope / typical : 1.0;

    const double hp_sigma = highpass_sigma_px * out.scale, win = window_sigma_px * out.scale;
    const Grid a = high_pass(shading(surf, mask, rows, cols, pixel, e), mask, rows, cols, hp_sigma);
    const Grid b =
        high_pass(shading(linear, mask, rows, cols, pixel, e), mask, rows, cols, hp_sigma);
    Grid ma = a, mb = b, maa = product(a, a), mbb = product(b, b), mab = product(a, b);
    for (Grid* g : {&ma, &mb, &maa, &mbb, &mab})
        blur(*g, mask, rows, cols, win);

    std::vector<double> contrast_a, contrast_b;
    double correlation_sum = 0.0;
    long long correlated = 0;
    for (std::size_t i = 0; i < inner.size(); ++i) {
        if (!inner[i])
            continue;
        contrast_a.push_back(std::sqrt(std::max(0.0, double(maa[i]))));
        contrast_b.push_back(std::sqrt(std::max(0.0, double(mbb[i]))));
        const double va = double(maa[i]) - double(ma[i]) * ma[i];
        const double vb = double(mbb[i]) - double(mb[i]) * mb[i];
        // Flat in the window (float noise only): no correlation to speak of.
        const double flat = 1e-10;
        if (va > flat && vb > flat) {
            const double cov = double(mab[i]) - double(ma[i]) * mb[i];
            correlation_sum += std::clamp(cov / std::sqrt(va * vb), -1.0, 1.0);
            ++correlated;
        }
    }
    out.cells = static_cast<long long>(contrast_a.size());
    const double base = median(contrast_b);
    out.shade_gain = base > 0.0 ? median(contrast_a) / base : 0.0;
    out.shade_fidelity = correlated > 0 ? correlation_sum / double(correlated) : 0.0;
    return out;
}

} // namespace

} // namespace basso::relief
