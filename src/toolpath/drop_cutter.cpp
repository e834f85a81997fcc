#include "basso/toolpath/drop_cutter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace basso::toolpath {

DropCutter::DropCutter(const HeightField& relief, const tool::Cutter& cutter, double rim_margin_mm,
                       Surface surface)
    : m_relief(&relief), m_cutter(cutter)
{
    if (surface == Surface::triangles)
        m_tri = std::make_shared<const morph::TriangleDrop>(relief, cutter,
                                                            std::max(0.0, rim_margin_mm));
    const double r = cutter.radius() + std::max(0.0, rim_margin_mm);
    // The same rim slack as morph::Footprint, so a centre exactly on the rim counts.
    m_r2 = r * r * (1.0 + 1e-9);
    m_margin = std::max(0.0, rim_margin_mm);
    m_flat = cutter.shape() == tool::Shape::flat;
    m_ball = cutter.shape() == tool::Shape::ball;
    // The very expressions of tool::Cutter::height_at (radians = deg * pi / 180).
    constexpr double pi = std::numbers::pi;
    switch (cutter.shape()) {
    case tool::Shape::bull:
        m_k0 = cutter.radius() - cutter.corner_radius();
        break;
    case tool::Shape::vbit:
        m_k0 = std::tan(cutter.angle() / 2.0 * pi / 180.0);
        break;
    case tool::Shape::tapered_ball: {
        const double a = cutter.angle() * pi / 180.0;
        m_k0 = cutter.tip_radius() * std::cos(a);
        m_k1 = cutter.tip_radius() * (1.0 - std::sin(a));
        m_k2 = std::tan(a);
        break;
    }
    default:
        break;
    }
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    for (float h : relief.heights())
        if (std::isfinite(h)) {
            lo = std::min(lo, static_cast<double>(h));
            hi = std::max(hi, static_cast<double>(h));
        }
    m_floor = std::isfinite(lo) ? lo : 0.0;
    m_top = hi;
    const double reach = std::sqrt(m_r2);
    m_cut_lift.resize(cut_steps + 1);
    for (int i = 0; i <= cut_steps; ++i) {
        const double d = reach * i / cut_steps;
        m_cut_lift[static_cast<std::size_t>(i)] = lift(std::min(m_r2, d * d), cutter.radius());
    }
    for (int i = cut_steps - 1; i >= 0; --i)
        m_cut_lift[static_cast<std::size_t>(i)] = std::min(
            m_cut_lift[static_cast<std::size_t>(i)], m_cut_lift[static_cast<std::size_t>(i) + 1]);
}

double DropCutter::reach_above(double best) const noexcept
{
    // A cell at distance >= reach * i / cut_steps lifts by >= m_cut_lift[i]
    // (lift never decreases with the distance, up to rounding of ~1e-16
    // mm that the 1e-9 covers), so it stays under m_top - m_cut_lift[i].
    const double reach = std::sqrt(m_r2);
    if (!(best > -std::numeric_limits<double>::infinity()))
        return reach;
    const double need = m_top - best + 1e-9;
    const auto it = std::lower_bound(m_cut_lift.begin(), m_cut_lift.end(), need);
    if (it == m_cut_lift.end())
        return reach;
    const double d = reach * static_cast<double>(it - m_cut_lift.begin()) / cut_steps;
    return std::min(reach, d * (1.0 + 1e-9) + 1e-12);
}

void DropCutter::scan_at(double x, double y, double cut, double& best) const noexcept
{
    const HeightField& f = *m_relief;
    const double px = f.pixel();
    const double rad = m_cutter.radius();
    const double cut2 = std::min(m_r2, cut * cut);
    const int rows = f.rows();
    const int cols = f.cols();
    // Cell column c has centre (c + 0.5) px; row r has centre (rows - r - 0.5) px.
    const int c_lo = std::max(0, static_cast<int>(std::ceil((x - cut) / px - 0.5 - 1e-9)));
    const int c_hi = std::min(cols - 1, static_cast<int>(std::floor((x + cut) / px - 0.5 + 1e-9)));
    const int r_lo = std::max(0, static_cast<int>(std::ceil(rows - 0.5 - (y + cut) / px - 1e-9)));
    const int r_hi =
        std::min(rows - 1, static_cast<int>(std::floor(rows - 0.5 - (y - cut) / px + 1e-9)));
    for (int r = r_lo; r <= r_hi; ++r) {
        const double dy = (rows - r - 0.5) * px - y;
        const double rest = cut2 - dy * dy;
        if (rest < 0.0)
            continue;
        const double half = std::sqrt(rest);
        const int a = std::max(c_lo, static_cast<int>(std::ceil((x - half) / px - 0.5)));
        const int b = std::min(c_hi, static_cast<int>(std::floor((x + half) / px - 0.5)));
        const float* row = f.heights().data() + f.index(r, 0);
        for (int c = a; c <= b; ++c) {
            const double h = row[c];
            // t >= 0: a cell no higher than the best so far cannot win.
            if (!(h > best))
                continue;
            const double dx = (c + 0.5) * px - x;
            const double d2 = dx * dx + dy * dy;
            if (d2 > m_r2)
                continue;
            const double t = lift(d2, rad);
            best = std::max(best, h - t);
        }
    }
}

double DropCutter::at(double x, double y) const noexcept
{
    // The cells next to the axis first: what they give rules out most of a
    // tall tool's footprint (reach_above). The result is the same maximum
    // over the same cells in another order.
    double best = -std::numeric_limits<double>::infinity();
    scan_at(x, y, std::min(std::sqrt(m_r2), m_relief->pixel()), best);
    scan_at(x, y, reach_above(best), best);
    // The faces only where they beat the points: most blocks are pruned.
    return m_tri ? m_tri->above(x, y, best).z : best;
}

void DropCutter::scan_segment(double ax, double ay, double bx, double by, double cut,
                              double& best) const noexcept
{
    const HeightField& f = *m_relief;
    const double px = f.pixel();
    const double rad = m_cutter.radius();
    const int rows = f.rows(), cols = f.cols();
    const double x0 = std::min(ax, bx) - cut, x1 = std::max(ax, bx) + cut;
    const double y0 = std::min(ay, by) - cut, y1 = std::max(ay, by) + cut;
    const int c_lo = std::max(0, static_cast<int>(std::ceil(x0 / px - 0.5 - 1e-9)));
    const int c_hi = std::min(cols - 1, static_cast<int>(std::floor(x1 / px - 0.5 + 1e-9)));
    const int r_lo = std::max(0, static_cast<int>(std::ceil(rows - 0.5 - y1 / px - 1e-9)));
    const int r_hi = std::min(rows - 1, static_cast<int>(std::floor(rows - 0.5 - y0 / px + 1e-9)));
    const double dx = bx - ax, dy = by - ay;
    const double len2 = dx * dx + dy * dy;
    for (int r = r_lo; r <= r_hi; ++r) {
        const double qy = (rows - r - 0.5) * px;
        const float* row = f.heights().data() + f.index(r, 0);
        for (int c = c_lo; c <= c_hi; ++c) {
            const double h = row[c];
            if (!(h > best))
                continue;
            const double qx = (c + 0.5) * px;
            double t = len2 > 0 ? ((qx - ax) * dx + (qy - ay) * dy) / len2 : 0.0;
            t = std::clamp(t, 0.0, 1.0);
            const double ex = qx - (ax + t * dx), ey = qy - (ay + t * dy);
            const double d2 = ex * ex + ey * ey;
            if (d2 > m_r2)
                continue;
            best = std::max(best, h - lift(d2, rad));
        }
    }
}

double DropCutter::segment_bound(double ax, double ay, double bx, double by) const noexcept
{
    // As at(): the cells next to the segment first, then only as far as
    // they leave anything to beat (a cell beyond the cut, if inside the
    // box, lifts by the cut at least: it cannot raise best either).
    double best = -std::numeric_limits<double>::infinity();
    scan_segment(ax, ay, bx, by, std::min(std::sqrt(m_r2), m_relief->pixel()), best);
    scan_segment(ax, ay, bx, by, reach_above(best), best);
    return m_tri ? m_tri->segment_bound(ax, ay, bx, by, best) : best;
}

} // namespace basso::toolpath
