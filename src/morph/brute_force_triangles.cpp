// Brute-force drop-cutter on the triangulated height field (brute_force.hpp):
// a test oracle, every triangle within reach maximised on its own.
#include "basso/morph/brute_force.hpp"

#include "dilate.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace basso::morph {

namespace {

constexpr double minus_inf = -std::numeric_limits<double>::infinity();

struct P2 {
    double x = 0.0, y = 0.0;
};

struct Arg {
    double value = minus_inf;
    double u = 0.0;
    void offer(double v, double at)
    {
        if (v > value) {
            value = v;
            u = at;
        }
    }
};

/// Maximum of a concave (unimodal) f on [a, b] and where, by golden-section
/// search; the ends count too. 120 steps shrink the bracket by 1e-25: the
/// value is exact to rounding, also at a kink.
template <class F> Arg golden_max(const F& f, double a, double b)
{
    Arg best;
    best.offer(f(a), a);
    best.offer(f(b), b);
    if (!(b > a))
        return best;
    constexpr double g = 0.61803398874989484820;
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = f(c), fd = f(d);
    for (int i = 0; i < 120 && b - a > 0.0; ++i) {
        if (fc >= fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    best.offer(fc, c);
    best.offer(fd, d);
    return best;
}

/// The best contact so far, in the local frame (axis at the origin).
struct Best {
    double z = minus_inf; // tool tip
    double x = 0.0, y = 0.0, h = 0.0;
    void offer(double tip, double sx, double sy, double sh)
    {
        if (tip > z)
            *this = {tip, sx, sy, sh};
    }
};

/// One query: the cutter's axis at the origin of the local frame.
class Oracle {
public:
    explicit Oracle(const tool::Cutter& cutter) : m_cutter(cutter), m_r(cutter.radius()) {}

    /// t(rho), +inf beyond the radius (a hair of slack for rounding).
    double t(double rho) const
    {
        if (rho > m_r * (1.0 + 1e-12))
            return std::numeric_limits<double>::infinity();
        return m_cutter.height_at(std::min(rho, m_r));
    }

    /// max over triangle (a, b, c) ∩ disk of h_lin - t, offered to best.
    void triangle(const std::array<P2, 3>& p, const std::array<double, 3>& z, Best& best) const
    {
        for (int i = 0; i < 3; ++i)
            edge(p[i], z[i], p[(i + 1) % 3], z[(i + 1) % 3], best);
        // The facet: gradient g of the plane through the three vertices.
        const double ux = p[1].x - p[0].x, uy = p[1].y - p[0].y;
        const double vx = p[2].x - p[0].x, vy = p[2].y - p[0].y;
        const double det = ux * vy - uy * vx;
        if (det == 0.0)
            return;
        const double dz1 = z[1] - z[0], dz2 = z[2] - z[0];
        const double gx = (dz1 * vy - dz2 * uy) / det, gy = (dz2 * ux - dz1 * vx) / det;
        const auto height = [&](double x, double y) {
            return z[0] + gx * (x - p[0].x) + gy * (y - p[0].y);
        };
        const auto inside = [&](double x, double y) {
            // Barycentric coordinates, with a relative hair for rounding.
            const double wx = x - p[0].x, wy = y - p[0].y;
            const double l1 = (wx * vy - wy * vx) / det, l2 = (ux * wy - uy * wx) / det;
            constexpr double eps = 1e-12;
            return l1 >= -eps && l2 >= -eps && l1 + l2 <= 1.0 + eps;
        };
        const auto candidate = [&](double x, double y) {
            if (inside(x, y)) {
                const double hl = height(x, y);
                best.offer(hl - t(std::hypot(x, y)), x, y, hl);
            }
        };
        candidate(0.0, 0.0);
        const double slope = std::hypot(gx, gy);
        if (slope > 0.0) {
            const double ex = gx / slope, ey = gy / slope;
            // Along the uphill ray h_lin - t is concave in rho: its maximum
            // is the maximum over the whole disk (h_lin - t falls sideways).
            const Arg top = golden_max([&](double rho) { return slope * rho - t(rho); }, 0.0, m_r);
            candidate(top.u * ex, top.u * ey);
            candidate(m_r * ex, m_r * ey);
        }
    }

private:
    /// max over the segment a-b clipped to the disk of h_lin - t.
    void edge(P2 a, double za, P2 b, double zb, Best& best) const
    {
        const double dx = b.x - a.x, dy = b.y - a.y;
        const double A = dx * dx + dy * dy;
        if (A == 0.0)
            return best.offer(za - t(std::hypot(a.x, a.y)), a.x, a.y, za);
        // |a + u d|^2 = R^2: A u^2 + 2 B u + C = 0.
        const double B = a.x * dx + a.y * dy, C = a.x * a.x + a.y * a.y - m_r * m_r;
        const double disc = B * B - A * C;
        if (disc < 0.0)
            return;
        const double root = std::sqrt(disc);
        // Roots without cancellation.
        const double q = B >= 0.0 ? -(B + root) : -(B - root);
        double u0 = q / A, u1 = q != 0.0 ? C / q : -u0;
        if (u0 > u1)
            std::swap(u0, u1);
        u0 = std::max(u0, 0.0);
        u1 = std::min(u1, 1.0);
        if (u0 > u1)
            return;
        const auto f = [&](double u) {
            return za + u * (zb - za) - t(std::hypot(a.x + u * dx, a.y + u * dy));
        };
        const Arg top = golden_max(f, u0, u1);
        best.offer(top.value, a.x + top.u * dx, a.y + top.u * dy, za + top.u * (zb - za));
    }

    tool::Cutter m_cutter;
    double m_r;
};

/// The two triangles of the block with NW corner (r, c), as io's relief mesh
/// splits it; calls emit(points, heights) for each.
template <class Emit>
void block_triangles(const float* h, const HeightField& f, int r, int c, double x, double y,
                     const Emit& emit)
{
    const std::size_t nw = f.index(r, c), ne = nw + 1, sw = f.index(r + 1, c), se = sw + 1;
    const double xw = f.x_of(c) - x, xe = f.x_of(c + 1) - x;
    const double yn = f.y_of(r) - y, ys = f.y_of(r + 1) - y;
    const P2 pnw{xw, yn}, pne{xe, yn}, psw{xw, ys}, pse{xe, ys};
    const double znw = h[nw], zne = h[ne], zsw = h[sw], zse = h[se];
    if (std::abs(h[sw] - h[ne]) <= std::abs(h[nw] - h[se])) {
        emit(std::array<P2, 3>{psw, pse, pne}, std::array<double, 3>{zsw, zse, zne});
        emit(std::array<P2, 3>{psw, pne, pnw}, std::array<double, 3>{zsw, zne, znw});
    } else {
        emit(std::array<P2, 3>{psw, pse, pnw}, std::array<double, 3>{zsw, zse, znw});
        emit(std::array<P2, 3>{pse, pne, pnw}, std::array<double, 3>{zse, zne, znw});
    }
}

Best drop_at(const HeightField& f, const float* h, const Oracle& tool, double radius, double x,
             double y)
{
    const double px = f.pixel();
    const int rows = f.rows(), cols = f.cols();
    // Cells whose centres are within the radius's bounding box, one more
    // each way for the blocks that reach in.
    const int c_lo = std::max(0, static_cast<int>(std::floor((x - radius) / px - 0.5)));
    const int c_hi = std::min(cols - 1, static_cast<int>(std::ceil((x + radius) / px - 0.5)));
    const int r_lo = std::max(0, static_cast<int>(std::floor(rows - 0.5 - (y + radius) / px)));
    const int r_hi =
        std::min(rows - 1, static_cast<int>(std::ceil(rows - 0.5 - (y - radius) / px)));
    Best best;
    // Vertices first (the point drop-cutter): a good bound for the pruning.
    for (int r = r_lo; r <= r_hi; ++r)
        for (int c = c_lo; c <= c_hi; ++c) {
            const double hv = h[f.index(r, c)], vx = f.x_of(c) - x, vy = f.y_of(r) - y;
            best.offer(hv - tool.t(std::hypot(vx, vy)), vx, vy, hv);
        }
    if (rows == 1 || cols == 1) {
        // A single row or column: segments only.
        for (int r = r_lo; r <= r_hi; ++r)
            for (int c = c_lo; c <= c_hi; ++c) {
                const int r2 = rows == 1 ? r : r + 1, c2 = cols == 1 ? c : c + 1;
                if (r2 >= rows || c2 >= cols || (r2 == r && c2 == c))
                    continue;
                const P2 a{f.x_of(c) - x, f.y_of(r) - y}, b{f.x_of(c2) - x, f.y_of(r2) - y};
                const double za = h[f.index(r, c)], zb = h[f.index(r2, c2)];
                // A degenerate triangle: its three edges are this segment.
                tool.triangle({a, b, b}, {za, zb, zb}, best);
            }
        return best;
    }
    for (int r = std::max(0, r_lo - 1); r <= std::min(rows - 2, r_hi); ++r)
        for (int c = std::max(0, c_lo - 1); c <= std::min(cols - 2, c_hi); ++c) {
            const double top = std::max({h[f.index(r, c)], h[f.index(r, c + 1)],
                                         h[f.index(r + 1, c)], h[f.index(r + 1, c + 1)]});
            // The block's box: no point of it is closer than this to the axis.
            const double bx = std::max({0.0, f.x_of(c) - x, x - f.x_of(c + 1)});
            const double by = std::max({0.0, f.y_of(r + 1) - y, y - f.y_of(r)});
            const double near = std::hypot(bx, by);
            if (near > radius * (1.0 + 1e-12) || !(top - tool.t(std::min(near, radius)) > best.z))
                continue;
            block_triangles(h, f, r, c, x, y,
                            [&](const std::array<P2, 3>& p, const std::array<double, 3>& z) {
                                tool.triangle(p, z, best);
                            });
        }
    return best;
}

} // namespace

SurfaceContact brute_force_triangle_drop(const HeightField& field, const tool::Cutter& cutter,
                                         double x, double y)
{
    std::vector<float> storage;
    const float* h = detail::material_heights(field, "cl surface", storage);
    const Best b = drop_at(field, h, Oracle(cutter), cutter.radius(), x, y);
    return {b.z, x + b.x, y + b.y, b.h};
}

HeightField brute_force_triangle_cl(const HeightField& field, const tool::Cutter& cutter)
{
    std::vector<float> storage;
    const float* h = detail::material_heights(field, "cl surface", storage);
    HeightField cl = field;
    const Oracle tool(cutter);
#pragma omp parallel for schedule(dynamic, 2)
    for (int r = 0; r < field.rows(); ++r)
        for (int c = 0; c < field.cols(); ++c)
            cl.at(r, c) = static_cast<float>(
                drop_at(field, h, tool, cutter.radius(), field.x_of(c), field.y_of(r)).z);
    return cl;
}

} // namespace basso::morph
