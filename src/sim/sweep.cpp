#include "basso/sim/sweep.hpp"

#include "basso/core/simd_clones.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace basso::sim {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
// mm: how far the ranges of needed_row are widened against rounding (the
// coordinates are computed there by other formulas than in the cell kernels).
constexpr double slack = 1e-9;

double radians(double degrees)
{
    return degrees * std::numbers::pi / 180.0;
}

// Interval of x where b0 <= k x + c <= b1.
bool linear_range(double k, double c, double b0, double b1, double& lo, double& hi)
{
    if (std::abs(k) < 1e-12) {
        lo = -infinity;
        hi = infinity;
        return c >= b0 && c <= b1;
    }
    const double a = (b0 - c) / k, b = (b1 - c) / k;
    lo = std::min(a, b);
    hi = std::max(a, b);
    return true;
}

// The Y range of the disc of radius rho around a centre at Y = cy cut by the
// half-plane (p - c) . (mx, my) >= -d, (mx, my) a unit vector.
void cap_y_range(double cy, double rho, double mx, double my, double d, double& lo, double& hi)
{
    lo = cy - rho;
    hi = cy + rho;
    if (d >= rho)
        return;
    const double h = std::sqrt(std::max(0.0, rho * rho - d * d)) * std::abs(mx);
    if (my * rho < -d) // the disc's top is outside: the chord's upper end
        hi = cy - d * my + h;
    if (my * rho > d) // the disc's bottom is outside
        lo = cy - d * my - h;
}

// Sweeper::lowest_tips_row for a ball (or, with `ball` false, a flat end
// mill whose bottom is at height `bottom`) on a move of non-zero length: its
// closed form, with selects instead of branches so that the loop vectorizes
// (sweep.cpp is built without errno and traps). The lowest tip over a cell is
// at the offset a along the move where the ball's contact meets the slope, or
// where a flat's chord of the disc leaves the move on the descending side
// (lowest_tip's best_offset for the one flat piece, in lowest_tip's
// operations), clamped to the move.
template <bool ball>
__attribute__((always_inline)) inline void
closed_form_row(double radius, double bottom, const Sweeper::Frame& f, double y, double x_first,
                double step, int n, double* out)
{
    // Locals, so that the stores to out cannot alias them.
    auto max = [](double a, double b) { return a < b ? b : a; }; // std::max
    auto min = [](double a, double b) { return b < a ? b : a; }; // std::min
    const double r2 = radius * radius;
    const double ux = f.ux, uy = f.uy, length = f.length, z0 = f.z0, slope = f.slope;
    const double x0 = f.x0, dy = y - f.y0;
    const double dx0 = x_first - x0;
    const double sign = ball ? (slope > 0.0 ? -f.ball_factor : f.ball_factor)
                             : (slope > 0.0   ? -1.0
                                : slope < 0.0 ? 1.0
                                              : 0.0);
    for (int i = 0; i < n; ++i) {
        const double dx = ball ? dx0 + i * step : (x_first + i * step) - x0;
        const double along = dx * ux + dy * uy;
        const double v = dy * ux - dx * uy;
        const double v2 = v * v;
        const double w = std::sqrt(max(0.0, r2 - v2));
        const double lo = max(-along, -w), hi = min(length - along, w);
        const double a = min(max(sign * w, lo), hi); // std::clamp where lo <= hi
        const double t = ball ? radius - std::sqrt(max(0.0, r2 - a * a - v2)) : bottom;
        const double z = z0 + slope * (along + a) + t;
        out[i] = (v2 > r2) | (lo > hi) ? infinity : z;
    }
}

// Cloned per instruction set: most of a finishing simulation.
BASSO_SIMD_CLONES void ball_tips_row(double radius, const Sweeper::Frame& f, double y,
                                     double x_first, double step, int n, double* out)
{
    closed_form_row<true>(radius, 0.0, f, y, x_first, step, n, out);
}

BASSO_SIMD_CLONES void flat_tips_row(double radius, double bottom, const Sweeper::Frame& f,
                                     double y, double x_first, double step, int n, double* out)
{
    closed_form_row<false>(radius, bottom, f, y, x_first, step, n, out);
}

// Sweeper::piece_root for a torus piece (tube radius a, centre circle b):
// the root alpha in [lo, hi] of phi(alpha) = m, or +inf. With u = (rho - b) /
// a (the sine of the angle on the tube), t'(rho) = u / sqrt(1 - u^2) and
// alpha / rho = sqrt(1 - v^2 / rho^2), so phi = m is, squared, the quartic
//   G(u) = u^2 ((1 + m^2) rho^2 - v^2) - m^2 rho^2 = 0,  rho = b + a u,
// with G <= 0 at the piece's inner end (rho = max(b, v)) and G = R^2 - v^2 >= 0
// at its outer one: one root in between, where phi = m. (The bisection of phi
// this replaces took 34 square-root steps per cell: a bull nose simulated 350
// times slower than a ball.) Newton's steps start from `u_start` (< 0: from
// the root for v = 0, u = m / sqrt(1 + m^2)); one that would leave the
// bracket is replaced by the secant through its ends (or by halving it). The
// lowest tip depends on the root only to second order (it is a minimum).
// *u_root (if given) receives the root's u, a row's next start.
double torus_root(double a, double b, double v, double m, double lo, double hi, double u_start,
                  double* u_root = nullptr)
{
    const double v2 = v * v, m2 = m * m;
    const auto u_of = [&](double alpha) {
        return std::clamp((std::sqrt(alpha * alpha + v2) - b) / a, 0.0, 1.0);
    };
    double u_lo = u_of(lo), u_hi = u_of(hi);
    const auto G = [&](double u, double& dG) {
        const double rho = b + a * u, q = (1.0 + m2) * rho * rho - v2;
        dG = 2.0 * u * q + 2.0 * a * rho * ((1.0 + m2) * u * u - m2);
        return u * u * q - m2 * rho * rho;
    };
    double dG = 0.0;
    double g_hi = G(u_hi, dG), g_lo = G(u_lo, dG);
    if (g_hi < 0.0)
        return infinity;
    double u = std::clamp(u_start >= 0.0 ? u_start : m / std::sqrt(1.0 + m2), u_lo, u_hi);
    int last = 0; // the end the step before moved: -1 the low one, 1 the high one
    for (int i = 0; i < 60 && u_hi - u_lo > 1e-15; ++i) {
        const double g = G(u, dG);
        if (g == 0.0)
            break;
        const int moved = g < 0.0 ? -1 : 1;
        if (g < 0.0)
            u_lo = u, g_lo = g;
        else
            u_hi = u, g_hi = g;
        // Illinois: the end that stays twice weighs half in the secant. A
        // plain secant creeps along G's flat stretch where v is just past the
        // flat piece (60 steps of 1e-5 in u, ending far from the root).
        if (moved == last)
            (moved < 0 ? g_hi : g_lo) *= 0.5;
        last = moved;
        // Newton's step, else the secant through the bracket's ends (G's
        // curvature sends Newton's steps out of it near the piece's ends).
        double next = u - g / dG;
        const bool newton = next > u_lo && next < u_hi;
        if (!newton)
            next = u_lo - g_lo * (u_hi - u_lo) / (g_hi - g_lo);
        if (!(next > u_lo && next < u_hi))
            next = 0.5 * (u_lo + u_hi);
        // Only Newton's step is small near the root: a secant's can be small
        // anywhere. Newton's steps shrink quadratically, so after one of 1e-7
        // the root is good to about 1e-14, and the lowest tip to its square
        // (stopping at 1e-13 instead took 5.5 steps a root on fine_y, not 4.1,
        // for the very same cut).
        const bool done = newton && std::abs(next - u) <= 1e-7;
        u = next;
        if (done)
            break;
    }
    if (u_root)
        *u_root = u;
    const double rho = b + a * u;
    return std::sqrt(std::max(0.0, rho * rho - v2));
}

// Sweeper::best_offset for a bull (a flat piece of radius b, then a torus of
// tube radius a out to `radius`), its root started at u_start (torus_root's).
double bull_best_offset(double a, double b, double radius, double v, double m, double u_start,
                        double* u_root)
{
    double alpha = std::sqrt(std::max(0.0, radius * radius - v * v)); // no piece has a root
    if (radius > v) { // (the flat piece has no root)
        const double r_lo = std::max(b, v);
        const double lo = std::sqrt(r_lo * r_lo - v * v);
        const double hi = std::sqrt(radius * radius - v * v);
        const double root = torus_root(a, b, v, m, lo, hi, u_start, u_root);
        if (root <= hi)
            alpha = std::max(root, lo);
    }
    return alpha;
}

// bull_best_offset from the default start, remembered per thread: a chain's
// segment needs the offsets of its rows' |v| at the next segment's slope
// (needed_row's a_next), and the next segment the same again (its rows'
// ranges, its row kernel's first cells). Direct-mapped on (v, m).
struct OffsetMemo {
    double a = -1.0, b = 0.0, radius = 0.0, v = 0.0, m = 0.0, alpha = 0.0, u = -1.0;
};
thread_local OffsetMemo offset_memo[512];

double remembered_bull_offset(double a, double b, double radius, double v, double m, double* u_root)
{
    const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
    const std::uint64_t h = (bits(v) * 0x9E3779B97F4A7C15ull) ^ (bits(m) * 0xC2B2AE3D27D4EB4Full);
    OffsetMemo& e = offset_memo[h >> 55];
    if (!(e.a == a && e.b == b && e.radius == radius && e.v == v && e.m == m)) {
        double u = -1.0;
        e = {a, b, radius, v, m, bull_best_offset(a, b, radius, v, m, -1.0, &u), u};
    }
    if (u_root && e.u >= 0.0)
        *u_root = e.u;
    return e.alpha;
}

/// A cell against a move of non-zero length (dx, dy: the cell minus the
/// move's start): its coordinate along the move and across it (v), the
/// half chord w of the tool's disc at v, and the offsets [lo, hi] the tool
/// centre can take on the move with the cell inside the disc; false when the
/// cell is out of reach. (lowest_tip's first steps, for the row loops.)
struct Reach {
    double along, v, v2, w, lo, hi;
};
inline bool reach_on(const Sweeper::Frame& f, double r2, double dx, double dy, Reach& c)
{
    c.along = dx * f.ux + dy * f.uy;
    c.v = dy * f.ux - dx * f.uy;
    c.v2 = c.v * c.v;
    if (c.v2 > r2)
        return false;
    c.w = std::sqrt(r2 - c.v2);
    c.lo = std::max(-c.along, -c.w);
    c.hi = std::min(f.length - c.along, c.w);
    return c.lo <= c.hi;
}

// Sweeper::needed_row's operations in the same order for a segment of non-zero
// length with a shared end, with selects instead of branches (but on the
// segment's own `ball` and `chained`): most rows of a finishing program's
// short segments have a few cells, and needed_row's mispredicted branches
// cost about as much as sweeping them. (GCC 12 does not vectorize the loop
// over the lines: it does not select on a condition that is the same for
// every line, such as the slope's sign.)
struct NeededLines {
    const Sweeper::Frame* f;
    const Sweeper::Frame* next; // links.next when the end is shared, else nullptr
    bool start_shared, end_shared;
    double radius;      // the stadium's (needed_row's `radius`)
    double full_radius; // the tool's
    double offset;      // known_offset(*f)
    double a_end, a_next;
};

inline double min_of(double a, double b) // std::min
{
    return b < a ? b : a;
}
inline double max_of(double a, double b) // std::max
{
    return a < b ? b : a;
}

// linear_range: the same values where it is true.
__attribute__((always_inline)) inline bool linear_range_selected(double k, double c, double b0,
                                                                 double b1, double& lo, double& hi)
{
    const bool level = std::abs(k) < 1e-12;
    const double a = (b0 - c) / k, b = (b1 - c) / k;
    lo = level ? -infinity : min_of(a, b);
    hi = level ? infinity : max_of(a, b);
    return level ? (c >= b0) & (c <= b1) : true;
}

// offset_range(f, v_min, v_max, a_lo, a_hi).
template <bool ball>
__attribute__((always_inline)) inline void
offsets_selected(const NeededLines& p, double v_min, double v_max, double& a_lo, double& a_hi)
{
    const Sweeper::Frame& f = *p.f;
    const double r2 = p.full_radius * p.full_radius;
    double alpha_lo = 0.0;
    double alpha_hi = std::sqrt(max_of(0.0, r2 - v_min * v_min));
    if (ball) {
        alpha_lo = f.ball_factor * std::sqrt(max_of(0.0, r2 - v_max * v_max));
        alpha_hi *= f.ball_factor;
    } else {
        alpha_hi = min_of(alpha_hi, p.offset);
    }
    const bool level = f.slope == 0.0;
    a_lo = level ? 0.0 : f.slope > 0.0 ? -alpha_hi : alpha_lo;
    a_hi = level ? 0.0 : f.slope > 0.0 ? -alpha_lo : alpha_hi;
}

template <bool ball, bool chained>
__attribute__((always_inline)) inline bool needed_line(const NeededLines& p, double y, double& lo,
                                                       double& hi)
{
    const Sweeper::Frame& f = *p.f;
    // footprint_row(f, y, p.radius)
    const double r = p.radius;
    lo = infinity;
    hi = -infinity;
    const auto end_disc = [&](double ex, double ey) {
        const double dy = y - ey;
        const bool in = std::abs(dy) <= r;
        const double half = std::sqrt(max_of(0.0, r * r - dy * dy));
        lo = in ? min_of(lo, ex - half) : lo;
        hi = in ? max_of(hi, ex + half) : hi;
    };
    end_disc(f.x0, f.y0);
    end_disc(f.x1, f.y1);
    const double dy = y - f.y0;
    const double c1 = dy * f.uy - f.x0 * f.ux;
    const double c2 = dy * f.ux + f.x0 * f.uy;
    double a0, a1, b0, b1;
    const bool along = linear_range_selected(f.ux, c1, 0.0, f.length, a0, a1);
    const bool across = linear_range_selected(-f.uy, c2, -r, r, b0, b1);
    const double l0 = max_of(a0, b0), h0 = min_of(a1, b1);
    const bool take = along & across & (l0 <= h0);
    lo = take ? min_of(lo, l0) : lo;
    hi = take ? max_of(hi, h0) : hi;
    const bool found = lo <= hi;
    // needed_row from here on
    const double v_lo = -f.uy * lo + c2, v_hi = -f.uy * hi + c2;
    const double v_min =
        (v_lo < 0.0) != (v_hi < 0.0) ? 0.0 : min_of(std::abs(v_lo), std::abs(v_hi));
    const double v_max = max_of(std::abs(v_lo), std::abs(v_hi));
    double a_lo, a_hi;
    offsets_selected<ball>(p, v_min, v_max, a_lo, a_hi);
    const double along_lo = p.start_shared ? -a_hi - slack : -infinity;
    const double along_hi = p.end_shared ? f.length - a_lo + slack : infinity;
    const bool inside = linear_range_selected(f.ux, c1, along_lo, along_hi, b0, b1);
    double l = inside ? max_of(lo, b0) : infinity;
    double h = inside ? min_of(hi, b1) : -infinity;
    if (chained) {
        const Sweeper::Frame& n = *p.next;
        const double ey = y - f.y1;
        const double rt = p.full_radius;
        const bool near = std::abs(ey) <= rt + slack;
        const double half = std::sqrt(max_of(0.0, rt * rt - ey * ey)) + slack;
        double w0 = f.x1 - half, w1 = f.x1 + half;
        const double n1 = (y - n.y0) * n.uy - n.x0 * n.ux;
        const bool past_end =
            linear_range_selected(f.ux, c1, f.length - p.a_end - slack, infinity, b0, b1);
        w0 = past_end ? max_of(w0, b0) : w0;
        w1 = past_end ? min_of(w1, b1) : -infinity;
        const bool before_next =
            linear_range_selected(n.ux, n1, -infinity, p.a_next + slack, b0, b1);
        w0 = before_next ? max_of(w0, b0) : w0;
        w1 = before_next ? min_of(w1, b1) : -infinity;
        const bool both = near & (w0 <= w1);
        l = both ? min_of(l, w0) : l;
        h = both ? max_of(h, w1) : h;
    }
    lo = max_of(lo, l);
    hi = min_of(hi, h);
    return found & (lo <= hi);
}

template <bool ball, bool chained>
__attribute__((always_inline)) inline void needed_each(const NeededLines& p, const double* y, int n,
                                                       double* lo, double* hi, unsigned char* found)
{
    for (int k = 0; k < n; ++k)
        found[k] = needed_line<ball, chained>(p, y[k], lo[k], hi[k]);
}

BASSO_SIMD_CLONES void needed_lines(const NeededLines& p, bool ball, const double* y, int n,
                                    double* lo, double* hi, unsigned char* found)
{
    if (ball && p.next)
        needed_each<true, true>(p, y, n, lo, hi, found);
    else if (ball)
        needed_each<true, false>(p, y, n, lo, hi, found);
    else if (p.next)
        needed_each<false, true>(p, y, n, lo, hi, found);
    else
        needed_each<false, false>(p, y, n, lo, hi, found);
}

} // namespace

Sweeper::Sweeper(const tool::Cutter& cutter) : m_radius(cutter.radius())
{
    const double r = m_radius;
    switch (cutter.shape()) {
    case tool::Shape::flat:
        m_pieces = {{Kind::flat, 0, r, 0, 0}};
        break;
    case tool::Shape::ball:
        m_pieces = {{Kind::sphere, 0, r, r, 0}};
        break;
    case tool::Shape::bull: {
        const double rc = cutter.corner_radius();
        m_pieces = {{Kind::flat, 0, r - rc, 0, 0}, {Kind::torus, r - rc, r, rc, r - rc}};
        break;
    }
    case tool::Shape::vbit: {
        const double tip = cutter.tip_radius();
        const double k = 1.0 / std::tan(radians(cutter.angle() / 2.0));
        m_pieces = {{Kind::flat, 0, tip, 0, 0}, {Kind::cone, tip, r, k, 0}};
        break;
    }
    case tool::Shape::tapered_ball: {
        const double a = radians(cutter.angle());
        const double rb = cutter.tip_radius();
        const double r_tangent = std::min(rb * std::cos(a), r);
        m_pieces = {{Kind::sphere, 0, r_tangent, rb, 0},
                    {Kind::cone, r_tangent, r, 1.0 / std::tan(a), 0}};
        break;
    }
    }
    std::erase_if(m_pieces, [](const Piece& p) { return !(p.r_hi > p.r_lo); });
    for (Piece& p : m_pieces)
        p.h_lo = cutter.height_at(p.r_lo);
    m_ball = cutter.shape() == tool::Shape::ball;
    m_flat = m_pieces.size() == 1 && m_pieces.front().kind == Kind::flat;
    m_bull = m_pieces.size() == 2 && m_pieces.front().kind == Kind::flat &&
             m_pieces.back().kind == Kind::torus;
    m_cone = !m_pieces.empty() && m_pieces.back().kind == Kind::cone &&
             (m_pieces.size() == 1 || (m_pieces.size() == 2 && (m_pieces[0].kind == Kind::sphere ||
                                                                m_pieces[0].kind == Kind::flat)));
}

// t(rho) from the pieces (Cutter::height_at recomputes the shape's
// trigonometry at every call); rho <= radius().
double Sweeper::height(double rho) const
{
    for (const Piece& p : m_pieces) {
        if (rho > p.r_hi && &p != &m_pieces.back())
            continue;
        switch (p.kind) {
        case Kind::flat:
            return p.h_lo;
        case Kind::sphere: // centred on the axis (ball, tapered ball tip)
            return p.a - std::sqrt(std::max(0.0, p.a * p.a - rho * rho));
        case Kind::cone:
            return p.h_lo + (rho - p.r_lo) * p.a;
        case Kind::torus: {
            const double d = rho - p.b;
            return p.h_lo + p.a - std::sqrt(std::max(0.0, p.a * p.a - d * d));
        }
        }
    }
    return 0.0;
}

Sweeper::Frame Sweeper::frame(const Segment& s)
{
    Frame f;
    f.x0 = s.x0;
    f.y0 = s.y0;
    f.z0 = s.z0;
    f.x1 = s.x1;
    f.y1 = s.y1;
    const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
    f.length = std::sqrt(dx * dx + dy * dy);
    f.z_low = std::min(s.z0, s.z1);
    if (f.length < 1e-9) {
        f.length = 0.0;
        return f;
    }
    f.ux = dx / f.length;
    f.uy = dy / f.length;
    f.slope = (s.z1 - s.z0) / f.length;
    f.ball_factor = std::abs(f.slope) / std::sqrt(1.0 + f.slope * f.slope);
    return f;
}

// Root of phi(alpha) = t'(rho) alpha / rho = m inside one piece (+inf if
// phi stays below m there). phi is non-decreasing because the bracket is convex.
double Sweeper::piece_root(const Piece& p, double v, double m, double lo, double hi) const
{
    switch (p.kind) {
    case Kind::flat:
        return infinity;
    case Kind::sphere: // t'(rho)/rho = 1/sqrt(a^2 - rho^2)
        return m * std::sqrt(std::max(0.0, p.a * p.a - v * v) / (1.0 + m * m));
    case Kind::cone: // t' = a
        return p.a <= m ? infinity : m * v / std::sqrt(p.a * p.a - m * m);
    case Kind::torus:
        return torus_root(p.a, p.b, v, m, lo, hi, -1.0);
    }
    return infinity;
}

double Sweeper::best_offset(double v, double m) const
{
    if (m_bull) // the same operations
        return remembered_bull_offset(m_pieces.back().a, m_pieces.back().b, m_radius, v, m,
                                      nullptr);
    for (const Piece& p : m_pieces) {
        if (p.r_hi <= v)
            continue;
        const double r_lo = std::max(p.r_lo, v);
        const double lo = std::sqrt(r_lo * r_lo - v * v);
        const double hi = std::sqrt(p.r_hi * p.r_hi - v * v);
        const double root = piece_root(p, v, m, lo, hi);
        if (root <= hi)
            return std::max(root, lo);
    }
    return std::sqrt(std::max(0.0, m_radius * m_radius - v * v));
}

double Sweeper::lowest_tip(const Frame& f, double qx, double qy) const
{
    const double dx = qx - f.x0, dy = qy - f.y0;
    const double r2 = m_radius * m_radius;
    if (f.length == 0.0) {
        const double d2 = dx * dx + dy * dy;
        return d2 > r2 ? infinity : f.z_low + height(std::sqrt(d2));
    }
    const double along = dx * f.ux + dy * f.uy;
    const double v = dy * f.ux - dx * f.uy;
    const double v2 = v * v;
    if (v2 > r2)
        return infinity;
    const double w = std::sqrt(r2 - v2);
    const double lo = std::max(-along, -w), hi = std::min(f.length - along, w);
    if (lo > hi)
        return infinity;
    double a = 0.0; // where the tool centre is, measured from q's foot on the line
    if (f.slope != 0.0) {
        // For a ball the root of the derivative is |m| sqrt((R^2 - v^2) / (1 + m^2)).
        const double alpha =
            m_ball ? f.ball_factor * w : best_offset(std::abs(v), std::abs(f.slope));
        a = f.slope > 0.0 ? -alpha : alpha; // lower z lies backwards on a rising move
    }
    a = std::clamp(a, lo, hi);
    const double rho2 = a * a + v2;
    if (m_ball)
        return f.z0 + f.slope * (along + a) + m_radius - std::sqrt(std::max(0.0, r2 - rho2));
    const double rho = std::min(std::sqrt(rho2), m_radius);
    return f.z0 + f.slope * (along + a) + height(rho);
}

void Sweeper::lowest_tips_row(const Frame& f, double y, double x_first, double step, int n,
                              double* out) const
{
    if (m_cone && f.length > 0.0) {
        // lowest_tip with best_offset and height written out for a sphere or
        // flat tip and a cone (tapered ball, V-bit) or a sharp cone: the same operations in
        // the same order, without the loops over the pieces.
        const Piece &p0 = m_pieces.front(), &p1 = m_pieces.back(); // p0 = p1: a sharp V
        const bool sphere = p0.kind == Kind::sphere;
        // the tip's radius; -1 without a tip (every rho is on the cone)
        const double radius = m_radius, r2 = radius * radius,
                     rt = m_pieces.size() == 2 ? p0.r_hi : -1.0;
        const double m = std::abs(f.slope), m_term = 1.0 + m * m;
        const double cone_root = p1.a <= m ? 0.0 : std::sqrt(p1.a * p1.a - m * m);
        const double dy = y - f.y0;
        for (int i = 0; i < n; ++i) {
            Reach c;
            if (!reach_on(f, r2, (x_first + i * step) - f.x0, dy, c)) {
                out[i] = infinity;
                continue;
            }
            const double along = c.along, v = c.v, v2 = c.v2, w = c.w, lo = c.lo, hi = c.hi;
            double a = 0.0;
            if (f.slope != 0.0) {
                const double av = std::abs(v);
                // The tip's range of offsets is [0, hi0] (its r_lo is 0: the
                // lower end is sqrt(v^2 - v^2) = 0), the cone's [hi0 or 0, w]
                // (its r_hi is the radius): the same values as best_offset's.
                double alpha = -1.0, lo1 = 0.0;
                if (rt > av) {
                    const double hi0 = std::sqrt(rt * rt - av * av);
                    lo1 = hi0;
                    const double root =
                        sphere ? m * std::sqrt(std::max(0.0, p0.a * p0.a - av * av) / m_term)
                               : infinity;
                    if (root <= hi0)
                        alpha = std::max(root, 0.0);
                }
                if (alpha < 0.0) {
                    const double root = p1.a <= m ? infinity : m * av / cone_root;
                    alpha = root <= w ? std::max(root, lo1) : w;
                }
                a = f.slope > 0.0 ? -alpha : alpha;
            }
            a = std::clamp(a, lo, hi);
            const double rho = std::min(std::sqrt(a * a + v2), radius);
            double t;
            if (rho > rt)
                t = p1.h_lo + (rho - p1.r_lo) * p1.a;
            else if (sphere)
                t = p0.a - std::sqrt(std::max(0.0, p0.a * p0.a - rho * rho));
            else
                t = p0.h_lo;
            out[i] = f.z0 + f.slope * (along + a) + t;
        }
        return;
    }
    if (m_bull && f.length > 0.0) {
        bull_tips_row(f, y, x_first, step, n, out);
        return;
    }
    if (m_flat && f.length > 0.0) {
        flat_tips_row(m_radius, m_pieces.front().h_lo, f, y, x_first, step, n, out);
        return;
    }
    if (!m_ball || f.length == 0.0) {
        for (int i = 0; i < n; ++i)
            out[i] = lowest_tip(f, x_first + i * step, y);
        return;
    }
    ball_tips_row(m_radius, f, y, x_first, step, n, out);
}

// lowest_tips_row for a bull nose (a flat piece, then a torus): lowest_tip's
// operations for these two pieces, each torus root started from the row's
// previous one (it moves little from one cell to the next: with the secant
// steps, 2.7 steps per root on the plaque's finishing instead of 5.3).
void Sweeper::bull_tips_row(const Frame& f, double y, double x_first, double step, int n,
                            double* out) const
{
    const Piece &flat = m_pieces.front(), &torus = m_pieces.back();
    const double radius = m_radius, r2 = radius * radius, b = torus.b;
    const double m = std::abs(f.slope);
    const double dy = y - f.y0;
    double u_prev = -1.0;
    for (int i = 0; i < n; ++i) {
        Reach c;
        if (!reach_on(f, r2, (x_first + i * step) - f.x0, dy, c)) {
            out[i] = infinity;
            continue;
        }
        const double along = c.along, v = c.v, v2 = c.v2, lo = c.lo, hi = c.hi;
        double a = 0.0;
        if (f.slope != 0.0) {
            // A row's first root is best_offset's (started alike): remembered.
            const double av = std::abs(v);
            const double alpha = u_prev < 0.0
                                     ? remembered_bull_offset(torus.a, b, radius, av, m, &u_prev)
                                     : bull_best_offset(torus.a, b, radius, av, m, u_prev, &u_prev);
            a = f.slope > 0.0 ? -alpha : alpha;
        }
        a = std::clamp(a, lo, hi);
        const double rho = std::min(std::sqrt(a * a + v2), radius);
        double t = flat.h_lo;
        if (rho > flat.r_hi) {
            const double d = rho - b;
            t = torus.h_lo + torus.a - std::sqrt(std::max(0.0, torus.a * torus.a - d * d));
        }
        out[i] = f.z0 + f.slope * (along + a) + t;
    }
}

double Sweeper::reach(double depth) const
{
    if (!(depth >= 0.0))
        return -1.0;
    for (const Piece& p : m_pieces) {
        const double h_hi = height(p.r_hi);
        if (h_hi <= depth)
            continue;                    // the whole piece is within reach
        const double e = depth - p.h_lo; // >= 0: the previous piece ends at h_lo
        double r = p.r_hi;
        switch (p.kind) {
        case Kind::flat: // t = h_lo <= depth on the whole piece
            break;
        case Kind::sphere: // a - sqrt(a^2 - r^2) = e
            r = std::sqrt(std::max(0.0, e * (2.0 * p.a - e)));
            break;
        case Kind::cone:
            r = p.r_lo + e / p.a;
            break;
        case Kind::torus: // h_lo + a - sqrt(a^2 - (r - b)^2) = depth
            r = p.b + std::sqrt(std::max(0.0, e * (2.0 * p.a - e)));
            break;
        }
        return std::clamp(r, p.r_lo, p.r_hi);
    }
    return m_radius;
}

bool Sweeper::footprint_row(const Frame& f, double y, double r, double& lo, double& hi) const
{
    lo = infinity;
    hi = -infinity;
    const double ends[2][2] = {{f.x0, f.y0}, {f.x1, f.y1}};
    for (const auto& e : ends) {
        const double dy = y - e[1];
        if (std::abs(dy) <= r) {
            const double half = std::sqrt(r * r - dy * dy);
            lo = std::min(lo, e[0] - half);
            hi = std::max(hi, e[0] + half);
        }
    }
    if (f.length > 0.0) {
        // along(x) = ux x + c1 in [0, L] and v(x) = -uy x + c2 in [-R, R].
        const double c1 = (y - f.y0) * f.uy - f.x0 * f.ux;
        const double c2 = (y - f.y0) * f.ux + f.x0 * f.uy;
        double a0, a1, b0, b1;
        if (linear_range(f.ux, c1, 0.0, f.length, a0, a1) &&
            linear_range(-f.uy, c2, -r, r, b0, b1)) {
            const double l = std::max(a0, b0), h = std::min(a1, b1);
            if (l <= h) {
                lo = std::min(lo, l);
                hi = std::max(hi, h);
            }
        }
    }
    return lo <= hi;
}

Sweeper::Frame Sweeper::prepare(const Segment& segment) const
{
    Frame f = frame(segment);
    f.max_offset = max_offset(f.slope);
    return f;
}

double Sweeper::max_offset(double slope) const
{
    const double m = std::abs(slope);
    if (m == 0.0)
        return 0.0;
    if (m_ball)
        return m / std::sqrt(1.0 + m * m) * m_radius;
    // best_offset returns max(root, lo) of the first piece whose root is at most
    // its hi (lo <= r_lo, root <= hi <= r_hi), or sqrt(R^2 - v^2) when no piece
    // has one, which only happens when the last piece's root exceeds its hi.
    double bound = 0.0;
    for (const Piece& p : m_pieces) {
        double root = p.r_hi; // flat and torus: anywhere in the piece
        if (p.kind == Kind::sphere)
            root = m * p.a / std::sqrt(1.0 + m * m);
        else if (p.kind == Kind::cone && p.a > m)
            root = m * p.r_hi / std::sqrt(p.a * p.a - m * m);
        bound = std::max(bound, std::min(p.r_hi, std::max(p.r_lo, root)));
    }
    return std::min(bound, m_radius);
}

void Sweeper::offset_range(const Frame& f, double v_min, double v_max, double& lo, double& hi) const
{
    lo = hi = 0.0;
    if (f.slope == 0.0)
        return;
    const double r2 = m_radius * m_radius;
    double alpha_lo = 0.0;
    double alpha_hi = std::sqrt(std::max(0.0, r2 - v_min * v_min));
    if (m_ball) { // alpha = ball_factor sqrt(R^2 - v^2), decreasing in |v|
        alpha_lo = f.ball_factor * std::sqrt(std::max(0.0, r2 - v_max * v_max));
        alpha_hi *= f.ball_factor;
    } else if (m_bull) {
        // The bull's best_offset is non-increasing in |v| too: phi = t'(rho)
        // alpha / rho = alpha (1 - b / rho) / sqrt(a^2 - (rho - b)^2) grows
        // with rho at a fixed alpha, so its root (capped by sqrt(R^2 - v^2),
        // also decreasing) does not grow. Its ends bound it, within a cell
        // where max_offset's R would leave half the disc to sweep.
        const double m = std::abs(f.slope);
        alpha_hi = best_offset(v_min, m);
        alpha_lo = v_max == v_min ? alpha_hi : best_offset(v_max, m);
    } else {
        alpha_hi = std::min(alpha_hi, known_offset(f));
    }
    if (f.slope > 0.0) { // the lowest point lies backwards on a rising move
        lo = -alpha_hi;
        hi = -alpha_lo;
    } else {
        lo = alpha_lo;
        hi = alpha_hi;
    }
}

bool Sweeper::needed_row(const Frame& f, const Links& links, double y, double& lo, double& hi,
                         double radius) const
{
    if (!footprint_row(f, y, radius, lo, hi))
        return false;
    if (f.length == 0.0 || !(links.start_shared || links.end_shared))
        return true;
    // On this line along(x) = ux x + c1 and v(x) = -uy x + c2.
    const double dy = y - f.y0;
    const double c1 = dy * f.uy - f.x0 * f.ux;
    const double c2 = dy * f.ux + f.x0 * f.uy;
    double a_lo, a_hi;
    line_offset_range(f, c2, lo, hi, a_lo, a_hi);
    // The clamped minimum is inside the segment where 0 < along + a < L.
    const double along_lo = links.start_shared ? -a_hi - slack : -infinity;
    const double along_hi = links.end_shared ? f.length - a_lo + slack : infinity;
    double l = -infinity, h = infinity, b0, b1;
    if (!linear_range(f.ux, c1, along_lo, along_hi, b0, b1)) {
        l = infinity;
        h = -infinity;
    } else {
        l = std::max(lo, b0);
        h = std::min(hi, b1);
    }
    if (links.end_shared && links.next) {
        // The cells at the end for both: along + a >= L here (a <= a_end) and
        // along' + a' <= 0 on the next segment (a' >= -a_next).
        const Frame& n = *links.next;
        // A bull's max_offset is R: it takes the line's own bounds instead.
        const double a_end = m_bull ? a_hi : f.slope >= 0.0 ? 0.0 : known_offset(f);
        const double a_next = m_bull           ? next_offset_bound(n, y, lo, hi)
                              : n.slope <= 0.0 ? 0.0
                                               : known_offset(n);
        const double ey = y - f.y1;
        const double r = m_radius;
        if (std::abs(ey) <= r + slack) {
            const double half = std::sqrt(std::max(0.0, r * r - ey * ey)) + slack;
            double w0 = f.x1 - half, w1 = f.x1 + half;
            const double n1 = (y - n.y0) * n.uy - n.x0 * n.ux;
            if (linear_range(f.ux, c1, f.length - a_end - slack, infinity, b0, b1)) {
                w0 = std::max(w0, b0);
                w1 = std::min(w1, b1);
            } else {
                w1 = -infinity;
            }
            if (linear_range(n.ux, n1, -infinity, a_next + slack, b0, b1)) {
                w0 = std::max(w0, b0);
                w1 = std::min(w1, b1);
            } else {
                w1 = -infinity;
            }
            if (w0 <= w1) {
                l = std::min(l, w0);
                h = std::max(h, w1);
            }
        }
    }
    lo = std::max(lo, l);
    hi = std::min(hi, h);
    return lo <= hi;
}

// -a'_lo: a bound of -a' over the next segment's cells of [lo, hi] on the
// line Y = y (offset_range over their |v'|), needed_row's a_next for a bull.
double Sweeper::next_offset_bound(const Frame& n, double y, double lo, double hi) const
{
    const double c2 = (y - n.y0) * n.ux + n.x0 * n.uy; // v'(x) = -uy' x + c2
    double a_lo, a_hi;
    line_offset_range(n, c2, lo, hi, a_lo, a_hi);
    return -a_lo;
}

void Sweeper::line_offset_range(const Frame& f, double c2, double lo, double hi, double& a_lo,
                                double& a_hi) const
{
    const double v_lo = -f.uy * lo + c2, v_hi = -f.uy * hi + c2;
    const double v_min =
        (v_lo < 0.0) != (v_hi < 0.0) ? 0.0 : std::min(std::abs(v_lo), std::abs(v_hi));
    const double v_max = std::max(std::abs(v_lo), std::abs(v_hi));
    offset_range(f, v_min, v_max, a_lo, a_hi);
}

void Sweeper::needed_row_ranges(const Frame& f, const Links& links, const double* y, int n,
                                double radius, double* lo, double* hi, unsigned char* found) const
{
    // The bull's offsets are roots: needed_row line by line.
    if (m_bull || f.length == 0.0 || !(links.start_shared || links.end_shared)) {
        for (int k = 0; k < n; ++k)
            found[k] = needed_row(f, links, y[k], lo[k], hi[k], radius);
        return;
    }
    const bool chained = links.end_shared && links.next;
    const double a_next = chained && links.next->slope > 0.0 ? known_offset(*links.next) : 0.0;
    const NeededLines p{&f,
                        chained ? links.next : nullptr,
                        links.start_shared,
                        links.end_shared,
                        radius,
                        m_radius,
                        known_offset(f),
                        f.slope >= 0.0 ? 0.0 : known_offset(f),
                        a_next};
    needed_lines(p, m_ball, y, n, lo, hi, found);
}

bool Sweeper::needed_rows(const Frame& f, const Links& links, double& y_lo, double& y_hi) const
{
    const double r = m_radius;
    const double s_lo = std::min(f.y0, f.y1) - r, s_hi = std::max(f.y0, f.y1) + r;
    y_lo = s_lo;
    y_hi = s_hi;
    if (f.length == 0.0 || !(links.start_shared || links.end_shared))
        return true;
    // needed_row's along range on every line holds in the one over all |v| in
    // [0, R] (offset_range widens with the range of |v|).
    double a_lo, a_hi;
    offset_range(f, 0.0, r, a_lo, a_hi);
    const double along_lo = std::max(links.start_shared ? -a_hi - slack : -r, -r - slack);
    const double along_hi =
        std::min(links.end_shared ? f.length - a_lo + slack : f.length + r, f.length + r + slack);
    // y = y0 + along uy + v ux over along in [along_lo, along_hi], |v| <= R.
    double lo = infinity, hi = -infinity;
    if (along_lo <= along_hi) {
        const double side = r * std::abs(f.ux) + slack;
        lo = f.y0 + std::min(along_lo * f.uy, along_hi * f.uy) - side;
        hi = f.y0 + std::max(along_lo * f.uy, along_hi * f.uy) + side;
    }
    if (links.end_shared && links.next) {
        // The cells at the end for both (needed_row): in the disc around the
        // end, along >= L - a_end and along' <= a_next on the next segment.
        const Frame& n = *links.next;
        const double a_end = f.slope >= 0.0 ? 0.0 : known_offset(f);
        const double a_next = n.slope <= 0.0 ? 0.0 : known_offset(n);
        const double rho = r + 2.0 * slack;
        double l1, h1, l2, h2;
        cap_y_range(f.y1, rho, f.ux, f.uy, a_end + slack, l1, h1);
        cap_y_range(f.y1, rho, -n.ux, -n.uy, a_next + slack, l2, h2);
        const double v_lo = std::max(l1, l2) - slack, v_hi = std::min(h1, h2) + slack;
        if (v_lo <= v_hi) {
            lo = std::min(lo, v_lo);
            hi = std::max(hi, v_hi);
        }
    }
    y_lo = std::max(lo, s_lo);
    y_hi = std::min(hi, s_hi);
    return y_lo <= y_hi;
}

} // namespace basso::sim
