#include "basso/toolpath/boundary.hpp"

#include "basso/core/error.hpp"
#include "basso/core/units.hpp"

#include <algorithm>
#include <cmath>

namespace basso::toolpath {

BoundaryParams parse_boundary(const std::string& text)
{
    BoundaryParams p;
    if (text == "stock")
        p.kind = BoundaryKind::stock;
    else if (text == "silhouette")
        p.kind = BoundaryKind::silhouette;
    else if (text == "circle")
        p.kind = BoundaryKind::circle;
    else if (text.rfind("circle:", 0) == 0) {
        p.kind = BoundaryKind::circle;
        p.circle_diameter_mm =
            require_positive(parse_number(text.substr(7), "boundary"), "boundary");
    } else
        throw InputError("boundary", "'" + text + "' is not stock, silhouette, circle or circle:D");
    return p;
}

namespace {

/// The foreground grown by `margin` mm: a cell is in when a foreground cell
/// centre lies within the margin of its centre.
std::vector<unsigned char> grow_mask(const HeightField& f, double margin)
{
    const int m = static_cast<int>(std::floor(std::max(0.0, margin) / f.pixel()));
    std::vector<unsigned char> out(f.mask().begin(), f.mask().end());
    if (m == 0)
        return out;
    const int rows = f.rows(), cols = f.cols();
    const double m2 = (margin / f.pixel()) * (margin / f.pixel()) + 1e-9;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            if (!f.foreground(r, c))
                continue;
            // Only edge cells grow anything.
            bool edge = false;
            for (int k = 0; k < 4 && !edge; ++k) {
                const int rr = r + (k == 0) - (k == 1), cc = c + (k == 2) - (k == 3);
                edge = rr < 0 || cc < 0 || rr >= rows || cc >= cols || !f.foreground(rr, cc);
            }
            if (!edge)
                continue;
            for (int dr = -m; dr <= m; ++dr)
                for (int dc = -m; dc <= m; ++dc) {
                    const int rr = r + dr, cc = c + dc;
                    if (rr >= 0 && cc >= 0 && rr < rows && cc < cols && dr * dr + dc * dc <= m2)
                        out[f.index(rr, cc)] = 1;
                }
        }
    return out;
}

} // namespace

Boundary::Boundary(const HeightField& relief, const BoundaryParams& params) : m_params(params)
{
    require_finite(params.margin_mm, "margin");
    m_width = relief.width_mm();
    m_height = relief.height_mm();
    m_x0 = 0.0;
    m_y0 = 0.0;
    m_x1 = m_width;
    m_y1 = m_height;
    if (params.kind == BoundaryKind::stock) {
        // A negative inset would reach past the stock: clipped to it, as every region.
        const double inset = std::max(0.0, params.margin_mm);
        m_x0 += inset;
        m_y0 += inset;
        m_x1 -= inset;
        m_y1 -= inset;
        if (!(m_x1 > m_x0) || !(m_y1 > m_y0))
            throw InputError("margin", "an inset this large leaves no stock to cut");
    } else if (params.kind == BoundaryKind::circle) {
        const double d = params.circle_diameter_mm > 0 ? params.circle_diameter_mm : m_width;
        if (d > std::min(m_width, m_height) + 1e-9)
            throw InputError("boundary", "circle of diameter " + std::to_string(d) +
                                             " mm is larger than the stock (" +
                                             std::to_string(m_width) + " x " +
                                             std::to_string(m_height) + " mm)");
        m_cx = m_width / 2;
        m_cy = m_height / 2;
        m_radius = d / 2 + params.margin_mm;
        if (!(m_radius > 0))
            throw InputError("margin", "a negative margin this large leaves no circle to cut");
    } else {
        m_rows = relief.rows();
        m_cols = relief.cols();
        m_pixel = relief.pixel();
        m_grown = grow_mask(relief, params.margin_mm);
    }
}

bool Boundary::inside(double x, double y) const noexcept
{
    if (x < m_x0 || x > m_x1 || y < m_y0 || y > m_y1)
        return false;
    switch (m_params.kind) {
    case BoundaryKind::stock:
        return true;
    case BoundaryKind::circle:
        return (x - m_cx) * (x - m_cx) + (y - m_cy) * (y - m_cy) <= m_radius * m_radius;
    case BoundaryKind::silhouette:
        break;
    }
    const int c = std::clamp(static_cast<int>(x / m_pixel), 0, m_cols - 1);
    const int r = std::clamp(static_cast<int>(m_rows - y / m_pixel), 0, m_rows - 1);
    return m_grown[static_cast<std::size_t>(r) * m_cols + c] != 0;
}

namespace {

/// Clips [t0, t1] to where a <= o + t d <= b along one axis.
bool clip_axis(double o, double d, double a, double b, double& t0, double& t1)
{
    if (std::fabs(d) < 1e-12)
        return o >= a && o <= b;
    double ta = (a - o) / d, tb = (b - o) / d;
    if (ta > tb)
        std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    return t0 <= t1;
}

} // namespace

std::vector<std::pair<double, double>> Boundary::clip(double ox, double oy, double dx, double dy,
                                                      double t_min, double t_max) const
{
    std::vector<std::pair<double, double>> out;
    double t0 = t_min, t1 = t_max;
    if (!clip_axis(ox, dx, m_x0, m_x1, t0, t1) || !clip_axis(oy, dy, m_y0, m_y1, t0, t1))
        return out;
    if (m_params.kind == BoundaryKind::stock) {
        out.emplace_back(t0, t1);
    } else if (m_params.kind == BoundaryKind::circle) {
        // |o + t d - c|^2 = r^2 with |d| = 1.
        const double px = ox - m_cx, py = oy - m_cy;
        const double b = px * dx + py * dy;
        const double disc = b * b - (px * px + py * py - m_radius * m_radius);
        if (disc < 0)
            return out;
        const double s = std::sqrt(disc);
        const double a0 = std::max(t0, -b - s), a1 = std::min(t1, -b + s);
        if (a0 < a1)
            out.emplace_back(a0, a1);
    } else {
        // Walk the line in quarter cells; refine each crossing by bisection.
        const double step = m_pixel / 4;
        auto in = [&](double t) { return inside(ox + t * dx, oy + t * dy); };
        auto crossing = [&](double lo, double hi, bool lo_in) {
            for (int k = 0; k < 30; ++k) {
                const double mid = 0.5 * (lo + hi);
                (in(mid) == lo_in ? lo : hi) = mid;
            }
            return lo_in ? lo : hi; // a point that is inside
        };
        bool was = in(t0);
        double start = t0;
        double prev = t0;
        const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) / step)));
        for (int k = 1; k <= n; ++k) {
            const double t = k == n ? t1 : t0 + k * step;
            const bool now = in(t);
            if (now && !was)
                start = crossing(prev, t, false);
            if (!now && was) {
                const double end = crossing(prev, t, true);
                if (end > start)
                    out.emplace_back(start, end);
            }
            was = now;
            prev = t;
        }
        if (was && t1 > start)
            out.emplace_back(start, t1);
    }
    return out;
}

} // namespace basso::toolpath
