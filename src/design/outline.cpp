// Exact letter heights: distance to the outline's segments within the wall's
// reach, sign by scanline crossings.
#include "basso/design/outline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace basso::design {

namespace {

double segment_distance2(Point2 p, Point2 a, Point2 b) noexcept
{
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
    return ex * ex + ey * ey;
}

/// Integral of the wall's height from -infinity to x (see wall_profile).
double profile_integral(double x, double height, double wall) noexcept
{
    if (x > 0)
        return height * (x + 0.5 * wall);
    if (wall > 0 && x > -wall)
        return height * (x + wall) * (x + wall) / (2 * wall);
    return 0.0;
}

struct Window {
    int r0, r1, c0, c1; // inclusive rows/cols of the grid
    int width() const { return c1 - c0 + 1; }
};

/// Scanline fill: inside[r][c] for the cells of the window (non-zero rule).
std::vector<std::uint8_t> inside_cells(const Outline& outline, const GridWindow& g, const Window& w)
{
    const int rows = w.r1 - w.r0 + 1, cols = w.width();
    std::vector<std::vector<std::pair<double, int>>> crossings(static_cast<std::size_t>(rows));
    auto row_y = [&](int r) { return g.y0 - (r + 0.5) * g.pixel; };
    for (const auto& contour : outline.contours)
        for (std::size_t i = 0; i < contour.size(); ++i) {
            const Point2 a = contour[i], b = contour[(i + 1) % contour.size()];
            if (a.y == b.y)
                continue;
            const double ylo = std::min(a.y, b.y), yhi = std::max(a.y, b.y);
            // rows whose centre y satisfies ylo <= y < yhi
            const int rlo =
                std::max(w.r0, static_cast<int>(std::ceil((g.y0 - yhi) / g.pixel - 0.5)));
            const int rhi =
                std::min(w.r1, static_cast<int>(std::floor((g.y0 - ylo) / g.pixel - 0.5)));
            const int dir = b.y > a.y ? 1 : -1;
            for (int r = rlo; r <= rhi; ++r) {
                const double y = row_y(r);
                if (!(y >= ylo && y < yhi))
                    continue;
                const double x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
                crossings[static_cast<std::size_t>(r - w.r0)].push_back({x, dir});
            }
        }
    std::vector<std::uint8_t> inside(
        static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), 0);
    for (int r = 0; r < rows; ++r) {
        auto& xs = crossings[static_cast<std::size_t>(r)];
        std::sort(xs.begin(), xs.end());
        int winding = 0;
        std::size_t k = 0;
        for (int c = 0; c < cols; ++c) {
            const double x = g.x0 + (w.c0 + c + 0.5) * g.pixel;
            while (k < xs.size() && xs[k].first < x)
                winding += xs[k++].second;
            inside[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                   static_cast<std::size_t>(c)] = winding != 0 ? 1 : 0;
        }
    }
    return inside;
}

} // namespace

double wall_profile(double s, double height, double wall, double pixel) noexcept
{
    if (s >= 0.5 * pixel) // the flat top, or the field, across the whole cell
        return height;
    if (s <= -wall - 0.5 * pixel)
        return 0.0;
    return (profile_integral(s + 0.5 * pixel, height, wall) -
            profile_integral(s - 0.5 * pixel, height, wall)) /
           pixel;
}

int winding_number(const Outline& outline, Point2 p)
{
    int winding = 0;
    for (const auto& contour : outline.contours)
        for (std::size_t i = 0; i < contour.size(); ++i) {
            const Point2 a = contour[i], b = contour[(i + 1) % contour.size()];
            if ((a.y <= p.y) == (b.y <= p.y))
                continue;
            const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (x < p.x)
                winding += b.y > a.y ? 1 : -1;
        }
    return winding;
}

double signed_distance(const Outline& outline, Point2 p)
{
    double best = std::numeric_limits<double>::infinity();
    for (const auto& contour : outline.contours)
        for (std::size_t i = 0; i < contour.size(); ++i)
            best =
                std::min(best, segment_distance2(p, contour[i], contour[(i + 1) % contour.size()]));
    const double d = std::sqrt(best);
    return winding_number(outline, p) != 0 ? d : -d;
}

void rasterize_outline(const Outline& outline, double height, double wall, const GridWindow& g,
                       std::vector<float>& out)
{
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const auto& contour : outline.contours)
        for (const Point2& p : contour) {
            xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
            ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
        }
    if (xmin > xmax)
        return;
    const double reach = wall + 0.5 * g.pixel + 1e-9;
    auto col_of = [&](double x) { return static_cast<int>(std::floor((x - g.x0) / g.pixel)); };
    auto row_of = [&](double y) { return static_cast<int>(std::floor((g.y0 - y) / g.pixel)); };
    const Window w{std::max(0, row_of(ymax + reach)), std::min(g.rows - 1, row_of(ymin - reach)),
                   std::max(0, col_of(xmin - reach)), std::min(g.cols - 1, col_of(xmax + reach))};
    if (w.r0 > w.r1 || w.c0 > w.c1)
        return;
    const int cols = w.width(), rows = w.r1 - w.r0 + 1;
    const auto inside = inside_cells(outline, g, w);
    std::vector<double> dist2(inside.size(), reach * reach);
    for (const auto& contour : outline.contours)
        for (std::size_t i = 0; i < contour.size(); ++i) {
            const Point2 a = contour[i], b = contour[(i + 1) % contour.size()];
            const int ra = std::max(w.r0, row_of(std::max(a.y, b.y) + reach));
            const int rb = std::min(w.r1, row_of(std::min(a.y, b.y) - reach));
            const int ca = std::max(w.c0, col_of(std::min(a.x, b.x) - reach));
            const int cb = std::min(w.c1, col_of(std::max(a.x, b.x) + reach));
            for (int r = ra; r <= rb; ++r) {
                const double y = g.y0 - (r + 0.5) * g.pixel;
                double* row =
                    &dist2[static_cast<std::size_t>(r - w.r0) * static_cast<std::size_t>(cols)];
                for (int c = ca; c <= cb; ++c) {
                    const double d2 = segment_distance2({g.x0 + (c + 0.5) * g.pixel, y}, a, b);
                    row[c - w.c0] = std::min(row[c - w.c0], d2);
                }
            }
        }
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const std::size_t k = static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                                  static_cast<std::size_t>(c);
            const double d = std::min(std::sqrt(dist2[k]), reach);
            const double h = wall_profile(inside[k] ? d : -d, height, wall, g.pixel);
            if (h <= 0)
                continue;
            float& o = out[static_cast<std::size_t>(w.r0 + r) * static_cast<std::size_t>(g.cols) +
                           static_cast<std::size_t>(w.c0 + c)];
            o = std::max(o, static_cast<float>(h));
        }
}

} // namespace basso::design
