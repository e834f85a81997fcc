// The exact drop-cutter on the triangulated height field at any XY
// (triangle_drop.hpp): every face within reach maximised in closed form
// (or by the profile's bisection), pruned by a per-block bound.
#include "basso/morph/triangle_drop.hpp"

#include "basso/core/geometry.hpp"

#include "dilate.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace basso::morph {

namespace {

constexpr double minus_inf = TriangleDrop::minus_inf;

struct P2 {
    double x = 0.0, y = 0.0;
};

/// Distance from point p to the segment a-b.
double point_segment(P2 p, P2 a, P2 b)
{
    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    const double u =
        l2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
    return planar_length(p.x - (a.x + u * dx), p.y - (a.y + u * dy));
}

/// Distance from the box [x0, x1] x [y0, y1] to the segment a-b: 0 when they
/// meet (Liang-Barsky clip), else attained at an end of the segment or a
/// corner of the box (two disjoint convex polygons).
double box_segment(double x0, double x1, double y0, double y1, P2 a, P2 b)
{
    if (a.y == b.y || a.x == b.x) {
        // Along an axis (every grid line): the gaps per axis are plain intervals.
        const double gx = std::max({0.0, x0 - std::max(a.x, b.x), std::min(a.x, b.x) - x1});
        const double gy = std::max({0.0, y0 - std::max(a.y, b.y), std::min(a.y, b.y) - y1});
        return planar_length(gx, gy);
    }
    double u0 = 0.0, u1 = 1.0;
    const double dx = b.x - a.x, dy = b.y - a.y;
    bool meets = true;
    const auto clip = [&](double p, double q) {
        if (p == 0.0) {
            meets = meets && q >= 0.0;
        } else if (p < 0.0) {
            u0 = std::max(u0, q / p);
        } else {
            u1 = std::min(u1, q / p);
        }
    };
    clip(-dx, a.x - x0);
    clip(dx, x1 - a.x);
    clip(-dy, a.y - y0);
    clip(dy, y1 - a.y);
    if (meets && u0 <= u1)
        return 0.0;
    const auto to_box = [&](P2 p) {
        return planar_length(std::max({0.0, x0 - p.x, p.x - x1}),
                             std::max({0.0, y0 - p.y, p.y - y1}));
    };
    return std::min({to_box(a), to_box(b), point_segment({x0, y0}, a, b),
                     point_segment({x0, y1}, a, b), point_segment({x1, y0}, a, b),
                     point_segment({x1, y1}, a, b)});
}

/// Distance between the segments a-b and c-d: 0 when they cross, else at
/// an end of one of them.
double segment_segment(P2 a, P2 b, P2 c, P2 d)
{
    const auto cross = [](P2 o, P2 p, P2 q) {
        return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x);
    };
    const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
    if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
        ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))
        return 0.0;
    return std::min({point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b),
                     point_segment(d, a, b)});
}

/// Distance between a triangle (a segment: {a, b, b}) and the segment a-b:
/// 0 when an end lies inside it, else the nearest of its edges.
double triangle_segment(const std::array<P2, 3>& t, P2 a, P2 b)
{
    const auto cross = [](P2 o, P2 p, P2 q) {
        return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x);
    };
    const double area = cross(t[0], t[1], t[2]);
    if (area != 0.0) {
        const double s0 = cross(t[0], t[1], a) * area, s1 = cross(t[1], t[2], a) * area,
                     s2 = cross(t[2], t[0], a) * area;
        if (s0 >= 0.0 && s1 >= 0.0 && s2 >= 0.0)
            return 0.0;
    }
    return std::min({segment_segment(a, b, t[0], t[1]), segment_segment(a, b, t[1], t[2]),
                     segment_segment(a, b, t[2], t[0])});
}

/// max over one closed triangle (a segment: {a, b, b}) within reach of the
/// axis at the local origin of h_lin - t.
class Solver {
public:
    explicit Solver(const ContactProfile& profile) : m_p(profile), m_r(profile.radius()) {}

    /// The maximum, and in `at` a point of the triangle (relative to the
    /// axis) that attains it.
    double triangle(const std::array<P2, 3>& p, const std::array<double, 3>& z, P2& at) const
    {
        // h_lin - t is concave on the disk of reach, its free maximum x* at
        // the facet point d* uphill (facet()). x* in the triangle: that is
        // the maximum. Else the maximum over the triangle is where the
        // segment from it towards x* leaves the triangle (concave along the
        // segment, and no lower at x*): on an edge whose line has x* on its
        // outer side or on it, so the edges with x* strictly inside are skipped.
        P2 q, free{};
        bool has_free = false;
        const double vf = facet(p, z, q, free, has_free);
        if (vf > minus_inf) {
            at = q;
            return vf;
        }
        const auto cross = [](P2 o, P2 a, P2 b) {
            return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
        };
        double best = minus_inf;
        // The vertices first: an edge whose best point is at an end, or
        // whose bound cannot beat them, is then not solved (edge()).
        for (int i = 0; i < 3; ++i) {
            const double d = planar_length(p[i].x, p[i].y);
            if (d <= m_r * (1.0 + 1e-12) && z[i] - m_p.t(d) > best) {
                best = z[i] - m_p.t(d);
                at = p[i];
            }
        }
        for (int i = 0; i < 3; ++i) {
            const P2 a = p[i], b = p[(i + 1) % 3], o = p[(i + 2) % 3];
            if (has_free) {
                const double side = cross(a, b, o), xs = cross(a, b, free);
                if ((side > 0.0 && xs > 1e-12 * std::fabs(side)) ||
                    (side < 0.0 && xs < -1e-12 * std::fabs(side)))
                    continue; // x* strictly on the triangle's side of this edge
            }
            const double v = edge(a, z[i], b, z[(i + 1) % 3], q, best);
            if (v > best) {
                best = v;
                at = q;
            }
        }
        return best;
    }

private:
    /// The segment a-b: its line at distance q from the axis, the foot of the
    /// perpendicular at s = 0, a at s = sa; the best point of the chord of
    /// the disk clamped into the segment (concave along the line). -inf
    /// where it cannot beat `best`, the ends' value (the vertices, within
    /// reach: the caller has counted them).
    double edge(P2 a, double za, P2 b, double zb, P2& at, double best) const
    {
        const double dx = b.x - a.x, dy = b.y - a.y, len = planar_length(dx, dy);
        if (len == 0.0)
            return minus_inf;
        const double ex = dx / len, ey = dy / len;
        const double sa = a.x * ex + a.y * ey, q = std::abs(a.x * ey - a.y * ex);
        if (q > m_r)
            return minus_inf;
        const double w = std::sqrt(std::max(m_r * m_r - q * q, 0.0));
        const double lo = std::max(sa, -w), hi = std::min(sa + len, w);
        if (lo > hi)
            return minus_inf;
        const double m = (zb - za) / len;
        if (lo == sa && hi == sa + len && best > minus_inf &&
            edge_below(sa, len, q, za, zb, m, best))
            return minus_inf;
        const double s = m_p.along_line(m, q, w, lo, hi);
        at = {a.x + (s - sa) * ex, a.y + (s - sa) * ey};
        return za + (s - sa) * m - m_p.t(planar_length(s, q));
    }

    /// Whether f(s) = za + (s - sa) m - t(|(s, q)|) on [sa, sa + len], both
    /// ends strictly within reach and off the axis, stays at or below
    /// `best`: f is concave, so its slope at the ends says whether its
    /// maximum is an end (then a vertex, already in best), and their
    /// tangents bound it (they cross above its maximum). This spares most
    /// edges' Newton solve (the rim margin's, a bull's, a tapered ball's).
    bool edge_below(double sa, double len, double q, double za, double zb, double m,
                    double best) const
    {
        const double sb = sa + len;
        const double ra = planar_length(sa, q), rb = planar_length(sb, q);
        const double inside = m_r * (1.0 - 1e-9);
        if (!(ra > 0.0 && rb > 0.0 && ra < inside && rb < inside))
            return false;
        const double ka = m - m_p.slope(ra) * (sa / ra), kb = m - m_p.slope(rb) * (sb / rb);
        if (!(ka > 0.0) || !(kb < 0.0))
            return true; // monotone along the edge: its best is an end
        const double fa = za - m_p.t(ra), fb = zb - m_p.t(rb);
        const double cross = (fb - fa + ka * sa - kb * sb) / (ka - kb);
        return fa + ka * (cross - sa) + 1e-12 <= best;
    }

    /// The facet's interior: the point d* uphill of the axis (the axis on a
    /// level facet), when it lies in the triangle.
    double facet(const std::array<P2, 3>& p, const std::array<double, 3>& z, P2& at, P2& free,
                 bool& has_free) const
    {
        has_free = false;
        const double ux = p[1].x - p[0].x, uy = p[1].y - p[0].y;
        const double vx = p[2].x - p[0].x, vy = p[2].y - p[0].y;
        const double det = ux * vy - uy * vx;
        if (det == 0.0)
            return minus_inf;
        const double dz1 = z[1] - z[0], dz2 = z[2] - z[0];
        const double gx = (dz1 * vy - dz2 * uy) / det, gy = (dz2 * ux - dz1 * vx) / det;
        const double g = planar_length(gx, gy);
        double x = 0.0, y = 0.0, d = 0.0;
        if (g > 0.0) {
            d = m_p.along_ray(g);
            x = d * gx / g;
            y = d * gy / g;
        }
        free = {x, y};
        has_free = true;
        const double wx = x - p[0].x, wy = y - p[0].y;
        const double l1 = (wx * vy - wy * vx) / det, l2 = (ux * wy - uy * wx) / det;
        if (!(l1 >= 0.0 && l2 >= 0.0 && l1 + l2 <= 1.0))
            return minus_inf; // the best point is on an edge or a vertex
        at = {x, y};
        return z[0] + gx * wx + gy * wy - m_p.t(d);
    }

    const ContactProfile& m_p;
    double m_r;
};

} // namespace

TriangleDrop::TriangleDrop(const HeightField& field, const tool::Cutter& cutter, double margin_mm)
    : m_field(&field), m_rows(field.rows()), m_cols(field.cols()), m_profile(cutter, margin_mm)
{
    static std::atomic<std::uint64_t> next_id{1};
    m_id = next_id.fetch_add(1);
    m_h = detail::material_heights(field, "drop cutter", m_storage);
    m_reach = m_profile.radius() * (1.0 + 1e-12);
    // t' continuous on [0, reach) (the margin's flat start joins t'(0) = 0).
    const tool::Shape shape = cutter.shape();
    m_smooth = shape == tool::Shape::ball || shape == tool::Shape::bull ||
               shape == tool::Shape::tapered_ball;
    constexpr int table = 2048;
    const double r2 = m_reach * m_reach;
    m_table_scale = table / r2;
    m_t_table.resize(table);
    for (int i = 0; i < table; ++i)
        // Rounding: 1e-12 mm below t at the step's start (t's slope is finite there).
        m_t_table[static_cast<std::size_t>(i)] =
            m_profile.t(std::sqrt(r2 * i / table)) * (1.0 - 1e-12) - 1e-12;
    m_t_rest = m_t_table;
    for (int i = table - 2; i >= 0; --i)
        m_t_rest[static_cast<std::size_t>(i)] = std::min(m_t_rest[static_cast<std::size_t>(i)],
                                                         m_t_rest[static_cast<std::size_t>(i) + 1]);
    m_top = *std::max_element(m_h, m_h + static_cast<std::size_t>(m_rows) *
                                             static_cast<std::size_t>(m_cols));
}

double TriangleDrop::reach_above(double floor) const
{
    // t_below(d2) >= m_t_rest[i] for every d2 >= i / m_table_scale: a block
    // (its top <= m_top) that far off is at most floor - 1e-9, which the
    // callers' tests (bound > floor, or > best + bound_tie, best >= floor) reject.
    const double need = m_top - floor + 1e-9;
    const auto it = std::lower_bound(m_t_rest.begin(), m_t_rest.end(), need);
    const double whole = m_profile.radius();
    if (!(floor > minus_inf) || it == m_t_rest.end())
        return whole;
    const double d2 = static_cast<double>(it - m_t_rest.begin()) / m_table_scale;
    return std::min(whole, std::sqrt(d2 * (1.0 + 1e-9)) * (1.0 + 1e-9));
}

TriangleDrop::Box TriangleDrop::blocks_near(double x0, double y0, double x1, double y1) const
{
    const double px = m_field->pixel();
    const int dr = m_rows > 1 ? 1 : 0, dc = m_cols > 1 ? 1 : 0;
    Box b;
    b.c0 = static_cast<int>(std::max(0.0, std::floor(x0 / px - 0.5) - 1.0));
    b.c1 = static_cast<int>(std::min(m_cols - 1.0 - dc, std::ceil(x1 / px - 0.5)));
    b.r0 = static_cast<int>(std::max(0.0, std::floor(m_rows - 0.5 - y1 / px) - 1.0));
    b.r1 = static_cast<int>(std::min(m_rows - 1.0 - dr, std::ceil(m_rows - 0.5 - y0 / px)));
    if (dr == 0 && dc == 0)
        b.r1 = b.r0 - 1; // a single vertex: no faces
    return b;
}

template <class F> void TriangleDrop::faces_of(int r, int c, const F& f) const
{
    if (m_rows == 1 || m_cols == 1)
        return f(Face{r, c, 2});
    f(Face{r, c, 0});
    f(Face{r, c, 1});
}

void TriangleDrop::corners(const Face& f, std::array<int, 3>& rr, std::array<int, 3>& cc) const
{
    if (f.k == 2) {
        const int r2 = m_rows == 1 ? f.r : f.r + 1, c2 = m_rows == 1 ? f.c + 1 : f.c;
        rr = {f.r, r2, r2};
        cc = {f.c, c2, c2};
    } else {
        // io's relief mesh: along the diagonal whose ends differ less.
        const double nw = height(f.r, f.c), ne = height(f.r, f.c + 1);
        const double sw = height(f.r + 1, f.c), se = height(f.r + 1, f.c + 1);
        const int n = f.r, s = f.r + 1, w = f.c, e = f.c + 1;
        if (std::abs(sw - ne) <= std::abs(nw - se)) {
            rr = f.k == 0 ? std::array<int, 3>{s, s, n} : std::array<int, 3>{s, n, n};
            cc = f.k == 0 ? std::array<int, 3>{w, e, e} : std::array<int, 3>{w, e, w};
        } else {
            rr = f.k == 0 ? std::array<int, 3>{s, s, n} : std::array<int, 3>{s, n, n};
            cc = f.k == 0 ? std::array<int, 3>{w, e, w} : std::array<int, 3>{e, e, w};
        }
    }
}

double TriangleDrop::face_local(const Face& f, double x, double y) const
{
    double gx = 0.0, gy = 0.0;
    return face_local(f, x, y, gx, gy, false);
}

namespace {

/// The last face solves of this thread: a chord's bound, its halves' and the
/// samples between them ask for the same faces at the same points again.
struct SolveCache {
    struct Entry {
        std::uint64_t owner = 0; // TriangleDrop::m_id (0: empty)
        int r = -1, c = 0, k = 0;
        double x = 0.0, y = 0.0, v = 0.0, gx = 0.0, gy = 0.0;
    };
    static constexpr std::size_t size = 4096;
    std::array<Entry, size> entries;
    static std::size_t slot(int r, int c, int k, double x, double y)
    {
        std::uint64_t bx = 0, by = 0;
        std::memcpy(&bx, &x, sizeof bx);
        std::memcpy(&by, &y, sizeof by);
        // Whole-word mixes (murmur3's finalizer): the coordinates of cell
        // centres are short binary fractions, their low bits all zero, so a
        // product alone would send one face at every x to one slot.
        const auto mix = [](std::uint64_t h) {
            h ^= h >> 33;
            h *= 0xFF51AFD7ED558CCDull;
            h ^= h >> 33;
            h *= 0xC4CEB9FE1A85EC53ull;
            h ^= h >> 33;
            return h;
        };
        const std::uint64_t face =
            (static_cast<std::uint64_t>(static_cast<std::uint32_t>(r)) << 32) ^
            (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c)) << 2) ^
            static_cast<std::uint64_t>(k);
        const std::uint64_t h = mix(mix(mix(face) ^ bx) ^ by);
        return static_cast<std::size_t>(h) & (size - 1);
    }
};

} // namespace

double TriangleDrop::face_local(const Face& f, double x, double y, double& gx, double& gy,
                                bool gradient) const
{
    thread_local SolveCache cache;
    SolveCache::Entry& e = cache.entries[SolveCache::slot(f.r, f.c, f.k, x, y)];
    if (e.owner == m_id && e.r == f.r && e.c == f.c && e.k == f.k && e.x == x && e.y == y) {
        if (gradient) {
            gx = e.gx;
            gy = e.gy;
        }
        return e.v;
    }
    const double v = solve_face(f, x, y, gx, gy);
    e = {m_id, f.r, f.c, f.k, x, y, v, gx, gy};
    return v;
}

double TriangleDrop::solve_face(const Face& f, double x, double y, double& gx, double& gy) const
{
    const HeightField& fld = *m_field;
    std::array<int, 3> rr{}, cc{};
    corners(f, rr, cc);
    std::array<P2, 3> p;
    std::array<double, 3> z{};
    for (int i = 0; i < 3; ++i) {
        p[static_cast<std::size_t>(i)] = {fld.x_of(cc[static_cast<std::size_t>(i)]) - x,
                                          fld.y_of(rr[static_cast<std::size_t>(i)]) - y};
        z[static_cast<std::size_t>(i)] =
            height(rr[static_cast<std::size_t>(i)], cc[static_cast<std::size_t>(i)]);
    }
    P2 at;
    const double v = Solver(m_profile).triangle(p, z, at);
    {
        // g(p) = max over q of h(q) - t(|q - p|) is concave, and >= the
        // concave h(q*) - t(|q* - p'|) that touches it at p: where that is
        // differentiable in p' (t' continuous at rho = |q* - p|, the contact
        // strictly within reach) g is too, with the same gradient
        // t'(rho) (q* - p) / rho. Else NaN: no gradient.
        gx = gy = std::numeric_limits<double>::quiet_NaN();
        const double rho = planar_length(at.x, at.y);
        if (v > minus_inf && m_smooth && rho < m_profile.radius() * (1.0 - 1e-6)) {
            const double k = rho > 0.0 ? m_profile.slope(rho) : 0.0;
            if (rho == 0.0 || k == 0.0) {
                gx = gy = 0.0;
            } else {
                gx = k * at.x / rho;
                gy = k * at.y / rho;
            }
        }
    }
    return v;
}

double TriangleDrop::face_at(const Face& f, double x, double y) const
{
    return f.r < 0 ? minus_inf : face_local(f, x, y);
}

TriangleDrop::Contact TriangleDrop::above(double x, double y, double floor) const
{
    const double reach = reach_above(floor);
    const Box b = blocks_near(x - reach, y - reach, x + reach, y + reach);
    Contact best{floor, {}};
    for (int r = b.r0; r <= b.r1; ++r)
        for (int c = b.c0; c <= b.c1; ++c)
            above_block(r, c, x, y, best);
    return best;
}

void TriangleDrop::above_block(int r, int c, double x, double y, Contact& best) const
{
    const HeightField& fld = *m_field;
    const int dr = m_rows > 1 ? 1 : 0, dc = m_cols > 1 ? 1 : 0;
    const double yn = fld.y_of(r), ys = fld.y_of(r + dr);
    const double by = std::max({0.0, ys - y, y - yn});
    if (by > m_reach)
        return;
    const double bx = std::max({0.0, fld.x_of(c) - x, x - fld.x_of(c + dc)});
    const double near2 = bx * bx + by * by;
    if (near2 > m_reach * m_reach)
        return;
    const double top =
        std::max({height(r, c), height(r, c + dc), height(r + dr, c), height(r + dr, c + dc)});
    // No point of the block is higher or nearer the axis. A face that
    // cannot beat best.z by more than bound_tie is not solved: on level
    // ground every bound ties with the vertices' drop, within its rounding slack.
    const auto beats = [&](double bound) { return bound > best.z + bound_tie; };
    if (!beats(top - t_below(near2)))
        return;
    if (dr == 1 && dc == 1) {
        std::array<double, 4> corner{};
        const double off = block_tangent(r, c, x, y, 1.0, 0.0, 0.0, 0.0, 0.0, corner);
        if (off < std::numeric_limits<double>::infinity()) {
            if (!beats(std::max({corner[0], corner[1], corner[2], corner[3]}) + off))
                return;
            for (int k = 0; k < 2; ++k) {
                const Face f{r, c, k};
                if (!beats(face_tangent(f, corner) + off))
                    continue;
                const double v = face_local(f, x, y);
                if (v > best.z)
                    best = {v, f};
            }
            return;
        }
    }
    faces_of(r, c, [&](const Face& f) {
        const double v = face_local(f, x, y);
        if (v > best.z)
            best = {v, f};
    });
}

double TriangleDrop::block_tangent(int r, int c, double px, double py, double ex, double ey,
                                   double half, double z_mid, double z_slope,
                                   std::array<double, 4>& corner) const
{
    const HeightField& fld = *m_field;
    const double x0 = fld.x_of(c), x1 = fld.x_of(c + 1), yn = fld.y_of(r), ys = fld.y_of(r + 1);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (yn + ys);
    const double wx = cx - px, wy = cy - py, d = planar_length(wx, wy);
    if (!(d < m_profile.radius() * (1.0 - 1e-9)))
        return std::numeric_limits<double>::infinity();
    // phi(q, s) = t(|q - p - s e|) >= t(d) + k u . ((q - c) - s e), u = (c - p) / d,
    // k = t'(d) (0 at the axis: t >= t(0) = 0 is a tangent there too).
    const double k = d > 0.0 ? m_profile.slope(d) : 0.0;
    const double ux = d > 0.0 ? wx / d : 0.0, uy = d > 0.0 ? wy / d : 0.0;
    const double hx = 0.5 * (x1 - x0) * k * ux, hy = 0.5 * (yn - ys) * k * uy;
    // h - k u . (v - c) at the corners NW, NE, SW, SE.
    corner = {height(r, c) + hx - hy, height(r, c + 1) - hx - hy, height(r + 1, c) + hx + hy,
              height(r + 1, c + 1) - hx + hy};
    // Linear in s: at an end of [-half, half].
    const double ku = k * (ux * ex + uy * ey);
    const double along = std::max((ku - z_slope) * half, -(ku - z_slope) * half);
    // Rounding: the terms are a few mm, each off by ~1e-16 of it.
    return -m_profile.t(d) + along - z_mid + 1e-11;
}

double TriangleDrop::face_tangent(const Face& f, const std::array<double, 4>& corner) const
{
    // The corners of face k (corners()): SW-NE diagonal: {SW, SE, NE},
    // {SW, NE, NW}; NW-SE diagonal: {SW, SE, NW}, {SE, NE, NW}.
    const double nw = height(f.r, f.c), ne = height(f.r, f.c + 1);
    const double sw = height(f.r + 1, f.c), se = height(f.r + 1, f.c + 1);
    if (std::abs(sw - ne) <= std::abs(nw - se))
        return f.k == 0 ? std::max({corner[2], corner[3], corner[1]})
                        : std::max({corner[2], corner[1], corner[0]});
    return f.k == 0 ? std::max({corner[2], corner[3], corner[0]})
                    : std::max({corner[3], corner[1], corner[0]});
}

TriangleDrop::Segment TriangleDrop::segment(double ax, double ay, double bx, double by, double z0,
                                            double z1, double prune) const
{
    Segment g;
    g.ax = ax;
    g.ay = ay;
    g.bx = bx;
    g.by = by;
    g.z0 = z0;
    g.z1 = z1;
    g.prune = prune;
    g.len = planar_length(bx - ax, by - ay);
    g.ex = g.len > 0.0 ? (bx - ax) / g.len : 1.0;
    g.ey = g.len > 0.0 ? (by - ay) / g.len : 0.0;
    g.mx = 0.5 * (ax + bx);
    g.my = 0.5 * (ay + by);
    g.slope = g.len > 0.0 ? (z1 - z0) / g.len : 0.0;
    g.low = std::min(z0, z1) + prune;
    return g;
}

double TriangleDrop::dip(double ax, double ay, double bx, double by, double z0, double z1,
                         double prune) const
{
    const double reach = m_profile.radius();
    const Box bx_ = blocks_near(std::min(ax, bx) - reach, std::min(ay, by) - reach,
                                std::max(ax, bx) + reach, std::max(ay, by) + reach);
    const Segment seg = segment(ax, ay, bx, by, z0, z1, prune);
    double worst = minus_inf;
    for (int r = bx_.r0; r <= bx_.r1; ++r)
        for (int c = bx_.c0; c <= bx_.c1; ++c) {
            worst = dip_block(r, c, seg, worst);
            if (worst > prune)
                return worst;
        }
    return worst;
}

double TriangleDrop::dip_block(int r, int c, const Segment& seg, double worst) const
{
    const HeightField& fld = *m_field;
    const int dr = m_rows > 1 ? 1 : 0, dc = m_cols > 1 ? 1 : 0;
    const double ax = seg.ax, ay = seg.ay, bx = seg.bx, by = seg.by, z0 = seg.z0, z1 = seg.z1;
    const double prune = seg.prune, len = seg.len, ex = seg.ex, ey = seg.ey, mx = seg.mx,
                 my = seg.my;
    const double slope = seg.slope, low = seg.low;
    constexpr double e = 1e-6; // secant length (mm), as GridLineScan's
    const double yn = fld.y_of(r), ys = fld.y_of(r + dr);
    const double d = box_segment(fld.x_of(c), fld.x_of(c + dc), ys, yn, {ax, ay}, {bx, by});
    if (d > m_reach)
        return worst;
    const double top =
        std::max({height(r, c), height(r, c + dc), height(r + dr, c), height(r + dr, c + dc)});
    const double bound = top - t_below(d * d);
    if (!(bound > low))
        return worst;
    std::array<double, 4> corner{};
    const double off = dr == 1 && dc == 1 ? block_tangent(r, c, mx, my, ex, ey, 0.5 * len,
                                                          0.5 * (z0 + z1), slope, corner)
                                          : std::numeric_limits<double>::infinity();
    const bool has_tangent = off < std::numeric_limits<double>::infinity();
    if (has_tangent && !(std::max({corner[0], corner[1], corner[2], corner[3]}) + off > prune))
        return worst;
    faces_of(r, c, [&](const Face& f) {
        if (worst > prune)
            return;
        const double tangent =
            has_tangent ? face_tangent(f, corner) + off : std::numeric_limits<double>::infinity();
        if (!(tangent > prune))
            return;
        // The face's own bound: its highest vertex minus t at its
        // distance from the segment (the block's other face may be
        // nearer and higher).
        std::array<int, 3> rr{}, cc{};
        corners(f, rr, cc);
        std::array<P2, 3> q;
        double face_top = minus_inf;
        for (std::size_t i = 0; i < 3; ++i) {
            q[i] = {fld.x_of(cc[i]), fld.y_of(rr[i])};
            face_top = std::max(face_top, height(rr[i], cc[i]));
        }
        const double fd = triangle_segment(q, {ax, ay}, {bx, by});
        if (fd > m_reach || !(face_top - t_below(fd * fd) > low))
            return;
        const double face_bound = std::min(bound, face_top - t_below(fd * fd));
        const auto g = [&](double u) { return face_local(f, ax + u * ex, ay + u * ey); };
        // At each end the tangent (the exact gradient, where there
        // is one) or else the secant just outside.
        const auto g_slope = [&](double u, double& slope_out) {
            double gx = 0.0, gy = 0.0;
            const double val = face_local(f, ax + u * ex, ay + u * ey, gx, gy, true);
            slope_out = gx * ex + gy * ey; // NaN: none
            return val;
        };
        double v[3] = {face_bound, 0.0, 0.0}, k[3] = {0.0, 0.0, 0.0};
        int n = 1;
        double k0 = 0.0, k1 = 0.0;
        const double g0 = g_slope(0.0, k0), g1 = g_slope(len, k1);
        if (g0 > minus_inf) {
            if (std::isfinite(k0)) {
                v[n] = g0;
                k[n++] = k0;
            } else {
                const double gm = g(-e);
                if (gm > minus_inf) {
                    v[n] = g0;
                    k[n++] = (g0 - gm) / e;
                }
            }
        }
        if (g1 > minus_inf) {
            if (!std::isfinite(k1)) {
                const double gp = g(len + e);
                k1 = gp > minus_inf ? (gp - g1) / e : std::numeric_limits<double>::quiet_NaN();
            }
            if (std::isfinite(k1)) {
                k[n] = k1;
                v[n] = g1 - k1 * len;
                ++n;
            }
        }
        // min over the lines minus the chord: concave, piecewise
        // linear, so at an end or where two lines cross.
        const auto env = [&](double u) {
            double m = v[0] + k[0] * u;
            for (int i = 1; i < n; ++i)
                m = std::min(m, v[i] + k[i] * u);
            return m - (z0 + slope * u);
        };
        double top_dip = std::max(env(0.0), env(len));
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
                if (k[i] != k[j]) {
                    const double u = (v[j] - v[i]) / (k[i] - k[j]);
                    if (u > 0.0 && u < len)
                        top_dip = std::max(top_dip, env(u));
                }
        // Rounding of the secants' slopes: ~1e-8, over a segment; a
        // tangent's slope from a contact point solved to ~1e-13 mm in
        // value may be off by ~sqrt(1e-13 / R): 1e-6 covers both.
        worst = std::max(worst, std::min(tangent, top_dip + 1e-6 * (1.0 + len)));
    });
    return worst;
}

double TriangleDrop::face_bound(const Face& f, double ax, double ay, double bx, double by) const
{
    if (f.r < 0)
        return minus_inf;
    const HeightField& fld = *m_field;
    const int dr = m_rows > 1 ? 1 : 0, dc = m_cols > 1 ? 1 : 0;
    const double d = box_segment(fld.x_of(f.c), fld.x_of(f.c + dc), fld.y_of(f.r + dr),
                                 fld.y_of(f.r), {ax, ay}, {bx, by});
    if (d > m_reach)
        return minus_inf;
    const double top = std::max({height(f.r, f.c), height(f.r, f.c + dc), height(f.r + dr, f.c),
                                 height(f.r + dr, f.c + dc)});
    return top - m_profile.t(d);
}

void TriangleDrop::faces_near(double ax, double ay, double bx, double by, double floor,
                              std::vector<std::pair<Face, double>>& out) const
{
    out.clear();
    const double reach = m_profile.radius();
    const Box b = blocks_near(std::min(ax, bx) - reach, std::min(ay, by) - reach,
                              std::max(ax, bx) + reach, std::max(ay, by) + reach);
    for (int r = b.r0; r <= b.r1; ++r)
        for (int c = b.c0; c <= b.c1; ++c) {
            const double v = face_bound(Face{r, c, 0}, ax, ay, bx, by);
            if (v > floor)
                faces_of(r, c, [&](const Face& f) { out.emplace_back(f, v); });
        }
}

double TriangleDrop::segment_bound(double ax, double ay, double bx, double by, double floor) const
{
    // (face_bound's t(d) >= t_below(d^2): a block beyond this stays under floor.)
    const double reach = reach_above(floor);
    const Box b = blocks_near(std::min(ax, bx) - reach, std::min(ay, by) - reach,
                              std::max(ax, bx) + reach, std::max(ay, by) + reach);
    const double len = planar_length(bx - ax, by - ay);
    const double ux = len > 0.0 ? (bx - ax) / len : 0.0, uy = len > 0.0 ? (by - ay) / len : 0.0;
    // Secant length (mm) standing in for a tangent (as GridLineScan's).
    constexpr double e = 1e-6;
    double best = floor;
    for (int r = b.r0; r <= b.r1; ++r)
        for (int c = b.c0; c <= b.c1; ++c) {
            const double bound = face_bound(Face{r, c, 0}, ax, ay, bx, by);
            if (!(bound > best))
                continue;
            faces_of(r, c, [&](const Face& f) {
                // The face's contribution g along the segment is concave:
                // under the block bound and under its secants just outside
                // either end, extended inwards; their lower envelope peaks at
                // an end or where two of them cross. Tight as the segment
                // shrinks, unlike the block bound alone.
                const auto g = [&](double u) { return face_local(f, ax + u * ux, ay + u * uy); };
                double v[3] = {bound, 0.0, 0.0}, k[3] = {0.0, 0.0, 0.0};
                int n = 1;
                const double g0 = g(0.0), g1 = g(len);
                if (g0 > minus_inf) {
                    const double gm = g(-e);
                    if (gm > minus_inf) {
                        v[n] = g0;
                        k[n++] = (g0 - gm) / e;
                    }
                }
                if (g1 > minus_inf) {
                    const double gp = g(len + e);
                    if (gp > minus_inf) {
                        k[n] = (gp - g1) / e;
                        v[n] = g1 - k[n] * len;
                        ++n;
                    }
                }
                const auto env = [&](double u) {
                    double m = v[0] + k[0] * u;
                    for (int i = 1; i < n; ++i)
                        m = std::min(m, v[i] + k[i] * u);
                    return m;
                };
                double top = std::max(env(0.0), env(len));
                for (int i = 0; i < n; ++i)
                    for (int j = i + 1; j < n; ++j)
                        if (k[i] != k[j]) {
                            const double u = (v[j] - v[i]) / (k[i] - k[j]);
                            if (u > 0.0 && u < len)
                                top = std::max(top, env(u));
                        }
                // Rounding of the secants' slopes: ~1e-8, over a segment.
                best = std::max(best, std::min(bound, top + 1e-8 * (1.0 + len)));
            });
        }
    return best;
}

} // namespace basso::morph
