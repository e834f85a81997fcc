// The faces' row tables of a grid line on triangles (grid_line_scan.hpp):
// which blocks of faces can beat a level in a bracket, found without visiting
// the (R / pixel)^2 blocks within reach.
//
// Why the bound holds. Let q be the axis (any point of the bracket's
// segment S), phi(s) = t(|s - q|) the cutter's profile over the surface
// point s, and F a face with vertices v_i, all within reach of q. For s in F,
// s = sum l_i v_i (l_i >= 0, sum 1), h_lin(s) = sum l_i h(v_i), and
//
//   h_lin(s) - phi(s) = sum l_i (h(v_i) - phi(v_i)) + (sum l_i phi(v_i) - phi(s))
//                    <= max_i (h(v_i) - phi(v_i)) + E,
//
// where E bounds the convexity gap of phi on F. If the Hessian of phi is at
// most L on F (ContactProfile::hessian_bound over F's distances from q),
// Taylor along each segment s -> v_i (inside F) gives
// phi(v_i) <= phi(s) + grad phi(s).(v_i - s) + L/2 |v_i - s|^2; the weighted
// sum cancels the gradient terms, so E = L/2 max_s sum l_i |v_i - s|^2 =
// L/2 (circumradius)^2 = L pixel^2 / 4 for the grid's right isosceles
// triangles (legs one pixel). Over the segment S the vertex term is at most
// h(v) - t(dist(v, S)) and L is taken over the block's distances from S, so
//
//   every face of block B, anywhere on S  <=  max over B's vertices v of h(v) - K(v, B),
//   K(v, B) = t(dist(v, S)) - L(B, S) pixel^2 / 4     (B within reach from all of S), or
//   K(v, B) = t(dist(B, S))                            (the plain bound: no point of B is
//                                                       higher than its top or nearer)
//
// (either may be used for any block; the second where L is infinite or the
// first would be looser). This is where the faces can exceed the vertices'
// drop: E is the whole excess in the interior of the footprint (a ball's
// a^2 / (4 R) on smooth ground), and the plain bound takes the rest: faces
// cut by the rim (steep walls beyond a vertex out of reach), a V-bit's apex
// and tip edge, a ball's rim. K depends on the vertex's offset from the
// bracket only, so per line of vertices one max-plus scan (as the points'
// row maxima) gives each bracket's bound with K(v) = min over v's blocks, and
// per vertex the test h(v) - K(v) > level finds every block whose faces can
// beat the level (a block's bound is its vertices' largest h - K(v, B) <=
// h - K(v) at one of them). Only those blocks are solved or bounded.
#include "basso/toolpath/grid_line_scan.hpp"

#include "basso/core/geometry.hpp"
#include "basso/core/simd_clones.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace basso::toolpath {

namespace detail {

/// out[b] = max over j in [-J, J] with 0 <= b + j < n of row[b + j] - K[j + J],
/// for b in [1, n) (NaN never wins).
BASSO_SIMD_CLONES void row_bounds(const float* row, int n, const float* K, int J, float* out)
{
    for (int b = 0; b <= n; ++b)
        out[b] = -std::numeric_limits<float>::infinity();
    for (int j = -J; j <= J; ++j) {
        const float k = K[j + J];
        if (!(k < std::numeric_limits<float>::infinity()))
            continue;
        const int lo = std::max(1, -j), hi = std::min(n, n - j);
        const float* src = row + j;
        for (int b = lo; b < hi; ++b) {
            const float v = src[b] - k;
            out[b] = v > out[b] ? v : out[b];
        }
    }
}

} // namespace detail

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

/// The gap between the intervals [a0, a1] and [b0, b1] (0 when they meet).
double gap(double a0, double a1, double b0, double b1)
{
    return std::max({0.0, b0 - a1, a0 - b1});
}

/// Every line with a vertex of a face within reach of the line lies within
/// this (mm) of it: TriangleDrop's reach plus a pixel.
double face_reach(const morph::ContactProfile& prof, double px)
{
    return prof.radius() * (1.0 + 1e-12) + px * (1.0 + 1e-9);
}

float down(double v) // to float, rounded down
{
    float f = static_cast<float>(v);
    if (static_cast<double>(f) > v)
        f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}

float up(double v) // to float, rounded up
{
    float f = static_cast<float>(v);
    if (static_cast<double>(f) < v)
        f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

/// T0, T1 and Q of a face row dp (mm) off the line (grid_line_scan.hpp),
/// three arrays of 2J + 1 at `out`. Why Q bounds vertex_over_chord: along
/// a whole bracket (u in [0, len], len = px) a vertex's contribution minus
/// the chord, g(u), is concave with g'' >= -M, M the Hessian bound of
/// t(|q|) over the vertex's distances from the bracket. Its tangents at
/// the ends then lie under the chord from g(0) to g(len) plus M len u / 2
/// and M len (len - u) / 2: their lower envelope, which vertex_over_chord
/// takes, is at most max(g(0), g(len)) + M len^2 / 4; its rounding term adds
/// 1e-9 (1 + |k0| + |k1|), |k| <= t' at the farthest distance + |slope|.
void chord_tables(const morph::ContactProfile& prof, double px, double dp, int J, float* out)
{
    const int width = 2 * J + 1;
    float* T0 = out;
    float* T1 = out + width;
    float* Q = out + 2 * width;
    const auto t_low = [&](double d) { return prof.t(d * (1.0 - 1e-9)) * (1.0 - 1e-12) - 1e-13; };
    for (int j = -J; j <= J; ++j) {
        const double vs = (j + 1) * px; // the vertex's along, the bracket being [0, px]
        const double d0 = planar_length(vs, dp), d1 = planar_length(vs - px, dp);
        T0[j + J] = down(t_low(d0));
        T1[j + J] = down(t_low(d1));
        const double lo = planar_length(gap(0.0, px, vs, vs), dp) * (1.0 - 1e-9);
        const double hi = std::max(d0, d1) * (1.0 + 1e-9);
        const double m = prof.hessian_bound(lo, hi), k = prof.slope(hi);
        const double q = m * px * px * (1.0 + 1e-9) / 4.0 + 1e-9 * (1.0 + 2.0 * k) + 1e-11;
        Q[j + J] = std::isfinite(q) ? up(q) : std::numeric_limits<float>::infinity();
    }
}

/// Kc and Kcr (min of Kc over `run` offsets) of a face row (two arrays of
/// 2J + 1 at `out`), from its Kp,
/// Es and T0: for a point at the bracket's first centre, K with t at the
/// vertex's own distance from that point instead of the bracket's:
/// h - Kc bounds blocks_above's exact vertex bound there (its t, less
/// 1e-12, is at least T0 - 1e-12; a further 1e-12 covers the rounding).
void centre_tables(int J, int run, const float* Kp, const float* Es, const float* T0, float* out)
{
    const int width = 2 * J + 1;
    float* Kc = out;
    float* Kcr = out + width;
    for (int j = 0; j < width; ++j) {
        const double slack = static_cast<double>(T0[j]) - 1e-12 - static_cast<double>(Es[j]);
        Kc[j] = down(std::min(static_cast<double>(Kp[j]), slack) - 1e-12);
    }
    for (int j = 0; j < width; ++j) {
        float m = Kc[j];
        for (int i = j + 1; i < std::min(width, j + run); ++i)
            m = std::min(m, Kc[i]);
        Kcr[j] = m;
    }
}

} // namespace

int GridLineScan::face_offsets(const GridRaster& g)
{
    const double px = g.m_px;
    return static_cast<int>(std::ceil(face_reach(g.m_drop.triangles()->profile(), px) / px)) + 1;
}

void GridLineScan::add_face_row(const GridRaster& g, const double w[3], bool has_before,
                                bool has_after, detail::GridRowTables& tables)
{
    const double px = g.m_px;
    const morph::ContactProfile& prof = g.m_drop.triangles()->profile();
    const double radius = prof.radius();
    const double reach = radius * (1.0 + 1e-12); // TriangleDrop's
    const int J = tables.J, width = 2 * J + 1;
    const std::size_t at = tables.faces.size();
    tables.faces.resize(at + detail::GridRowTables::face_arrays * static_cast<std::size_t>(width));
    float* K = tables.faces.data() + at;
    float* Kp = K + width;
    float* Es = K + 2 * width;
    float* Kr = K + 3 * width;
    const auto t_lo = [&](double d) { return prof.t(d) * (1.0 - 1e-12) - 1e-12; };
    const double rho2_half = 0.25 * px * px; // circumradius^2 / 2 of a face
    const double dp = w[1];
    // The bracket's segment S: along [0, px] (from along(b - 1)); vertex
    // column b + j at along (j + 1) px; block a0 = b + i spans [(i + 1) px, (i + 2) px].
    for (int j = -J; j <= J; ++j) {
        const double vs = (j + 1) * px;
        const double dv = planar_length(gap(0.0, px, vs, vs), dp) * (1.0 - 1e-12);
        double kp = inf, es = -inf; // the plain blocks' least t, the slack blocks' largest E
        for (int side = 0; side < 2; ++side) { // the blocks before and after the line across
            if (!(side == 0 ? has_before : has_after))
                continue;
            const double w0 = w[side], w1 = w[side + 1];
            const double wlo = std::min(w0, w1), whi = std::max(w0, w1);
            for (int i : {j - 1, j}) {
                const double u0 = (i + 1) * px, u1 = (i + 2) * px;
                const double d_lo =
                    planar_length(gap(0.0, px, u0, u1), gap(0.0, 0.0, wlo, whi)) * (1.0 - 1e-12);
                if (d_lo > reach)
                    continue; // no point of the block within reach from S
                double du = 0.0;
                for (double x : {0.0, px})
                    for (double y : {u0, u1})
                        du = std::max(du, std::fabs(x - y));
                const double d_hi =
                    planar_length(du, std::max(std::fabs(wlo), std::fabs(whi))) * (1.0 + 1e-12);
                // One form per block, from the block alone (a vertex may not
                // mix them): the first where it is the tighter, roughly.
                bool slack = false;
                double e = 0.0;
                if (d_hi <= radius) {
                    e = prof.hessian_bound(d_lo, d_hi) * rho2_half * (1.0 + 1e-9) + 1e-12;
                    slack = e <= prof.t(d_hi) - prof.t(d_lo);
                }
                if (slack)
                    es = std::max(es, e);
                else
                    kp = std::min(kp, t_lo(d_lo));
            }
        }
        // K(v) = min over v's blocks: min(plain ones' t, t(dist) - the slack ones' largest E).
        const double k = std::min(kp, es > -inf ? t_lo(dv) - es : inf);
        K[j + J] = down(k);
        Kp[j + J] = down(kp);
        Es[j + J] = up(es);
    }
    for (int j = 0; j < width; ++j) {
        float m = K[j];
        for (int i = j + 1; i < std::min(width, j + GridRaster::chunk); ++i)
            m = std::min(m, K[i]);
        Kr[j] = m;
    }
    chord_tables(prof, px, dp, J, K + 4 * width);
    centre_tables(J, GridRaster::chunk, Kp, Es, K + 4 * width, K + 7 * width);
}

void GridLineScan::face_tables()
{
    const int n = m_g.m_along_n, N = m_g.m_perp_n;
    const double px = m_g.m_px;
    // Every line with a vertex of a face within reach: within reach + a pixel.
    const double wide = face_reach(m_tri->profile(), px);
    int p_lo = N, p_hi = -1;
    for (int p = 0; p < N; ++p) {
        if (std::fabs(m_g.perp_of(p) - m_perp) <= wide) {
            p_lo = std::min(p_lo, p);
            p_hi = std::max(p_hi, p);
        }
    }
    m_fp0 = p_lo;
    m_frows = std::max(0, p_hi - p_lo + 1);
    m_J = face_offsets(m_g);
    m_face_rows.assign(static_cast<std::size_t>(m_frows), nullptr);
    m_FB.assign(static_cast<std::size_t>(n + 1) * m_frows, -std::numeric_limits<float>::infinity());
    m_FBtop.assign(static_cast<std::size_t>(n + 1), -inf);
    if (m_frows == 0 || n < 2 || !m_g.m_finite)
        return;
    m_tables = true;
    // A line on the grid looks its inner rows up in the raster's tables
    // (the edge lines of vertices have blocks on one side only).
    const detail::GridRowTables& grid = m_g.m_grid_rows;
    std::vector<std::size_t> own(static_cast<std::size_t>(m_frows), 0);
    m_own.J = m_J;
    for (int jj = 0; jj < m_frows; ++jj) {
        const int p = m_fp0 + jj;
        const int k = m_line >= 0 ? p - m_line : 0;
        const bool inner = p >= 1 && p + 1 < N;
        if (m_fast && m_line >= 0 && inner && std::abs(k) <= m_g.m_grid_k && grid.J == m_J) {
            m_face_rows[static_cast<std::size_t>(jj)] =
                grid.face_row(static_cast<std::size_t>(k + m_g.m_grid_k));
            continue;
        }
        own[static_cast<std::size_t>(jj)] = m_own.faces.size();
        const double w[3] = {table_offset(p - 1), table_offset(p), table_offset(p + 1)};
        add_face_row(m_g, w, p >= 1, p + 1 < N, m_own);
    }
    std::vector<float> out(static_cast<std::size_t>(n + 1));
    for (int jj = 0; jj < m_frows; ++jj) {
        const std::size_t j = static_cast<std::size_t>(jj);
        if (!m_face_rows[j])
            m_face_rows[j] = m_own.faces.data() + own[j];
        const int p = m_fp0 + jj;
        const float* row = m_g.m_data + static_cast<std::size_t>(p) * n;
        detail::row_bounds(row, n, m_face_rows[j], m_J, out.data());
        for (int b = 1; b < n; ++b) {
            const float v = out[static_cast<std::size_t>(b)];
            m_FB[static_cast<std::size_t>(b) * m_frows + jj] = v;
            m_FBtop[static_cast<std::size_t>(b)] =
                std::max(m_FBtop[static_cast<std::size_t>(b)], v + m_g.m_pad);
        }
    }
}

bool GridLineScan::tabled(int b, double s0, double s1) const
{
    if (!m_tables || b < 1 || b >= m_g.m_along_n)
        return false;
    const double slack = 1e-9;
    return s0 >= along(b - 1) - slack && s1 <= along(b) + slack && s0 <= s1;
}

namespace {

/// An upper bound of max over u in [0, len] of c(u) - (z0 + slope u), where c
/// is a vertex's contribution h - t(rho(u)) along the chord (concave: t of a
/// distance is convex), from its values and one-sided slopes at the ends:
/// under the tangent at 0 going right and the tangent at len going left.
double vertex_over_chord(const morph::ContactProfile& prof, double h, double along_v, double dp,
                         double s0, double len, double z0, double slope)
{
    const auto end = [&](double s, double dir, double& k) {
        // Value and slope (d/du, u = s - s0) of c minus the chord at s; dir
        // +1: the right derivative (an upper line for u >= s), -1: the left
        // one (an upper line for u <= s). Rounded so the lines stay above.
        const double ds = s - along_v, rho = planar_length(ds, dp);
        const double value = h - prof.t(rho) * (1.0 - 1e-12) + 1e-12;
        // t'(rho) is the right derivative, at least the left one (t convex):
        // moving the tool away (rho grows) the line is exact, moving it
        // closer the slope taken is steeper on the side that keeps it above.
        const double tk = prof.slope(rho);
        const double drho = rho > 0.0 ? ds / rho : dir; // d rho / du towards dir
        k = -tk * drho - slope;
        return value - (z0 + slope * (s - s0));
    };
    double k0 = 0.0, k1 = 0.0;
    const double a = end(s0, 1.0, k0), b = end(s0 + len, -1.0, k1);
    if (!(std::isfinite(k0) && std::isfinite(k1) && std::isfinite(a) && std::isfinite(b)))
        return inf; // t' unbounded at a rim: no line (the caller keeps its other bound)
    // min(a + k0 u, b + k1 (u - len)) over [0, len]: at an end or where they cross.
    double top = std::max(std::min(a, b + k1 * -len), std::min(a + k0 * len, b));
    if (k0 != k1) {
        const double u = (b - a - k1 * len) / (k0 - k1);
        if (u > 0.0 && u < len)
            top = std::max(top, a + k0 * u);
    }
    // The slopes' rounding over a segment of at most a cell.
    return top + 1e-9 * (1.0 + std::fabs(k0) + std::fabs(k1));
}

} // namespace

void GridLineScan::blocks_above(int b, double s0, double s1, double level,
                                std::vector<std::pair<int, double>>& out,
                                const morph::TriangleDrop::Segment* chord) const
{
    out.clear();
    if (!(m_FBtop[static_cast<std::size_t>(b)] > level))
        return;
    const int n = m_g.m_along_n, J = m_J, width = 2 * J + 1;
    const morph::ContactProfile& prof = m_tri->profile();
    const float* bound = m_FB.data() + static_cast<std::size_t>(b) * m_frows;
    const double pad = m_g.m_pad;
    // A point at the bracket's first centre (the profile's samples): the
    // rows' Kc and Kcr bound its vertices instead of K and Krun.
    const bool centre = m_fast && !chord && s0 == s1 && s0 == along(b - 1);
    // A chord over the whole bracket: the rows' T0, T1 and Q hold for it.
    const bool whole = m_fast && chord && s0 == along(b - 1) && s1 == along(b);
    // Each block once, with its largest vertex bound (a vertex left out is at
    // most `level`): a stamp per block of the window this bracket can reach.
    const int first_p0 = m_fp0 - 1, first_a0 = b - J - 1, span = 2 * J + 2;
    thread_local std::vector<std::uint32_t> stamp;
    thread_local std::vector<std::uint32_t> slot;
    thread_local std::uint32_t generation = 0;
    const std::size_t window =
        static_cast<std::size_t>(m_frows + 1) * static_cast<std::size_t>(span);
    if (stamp.size() < window) {
        stamp.assign(window, 0);
        slot.assign(window, 0);
        generation = 0;
    }
    if (++generation == 0) { // wrapped: no stamp may look current
        std::fill(stamp.begin(), stamp.end(), 0u);
        generation = 1;
    }
    const auto add = [&](int p0, int a0, double v) {
        const std::size_t i =
            static_cast<std::size_t>(p0 - first_p0) * static_cast<std::size_t>(span) +
            static_cast<std::size_t>(a0 - first_a0);
        if (stamp[i] == generation) {
            double& best = out[slot[i]].second;
            best = std::max(best, v);
            return;
        }
        stamp[i] = generation;
        slot[i] = static_cast<std::uint32_t>(out.size());
        out.emplace_back(p0 * n + a0, v);
    };
    for (int jj = 0; jj < m_frows; ++jj) {
        if (!(bound[jj] + pad > level))
            continue;
        const int p = m_fp0 + jj;
        const double dp = m_g.perp_of(p) - m_perp;
        const float* row = m_g.m_data + static_cast<std::size_t>(p) * n;
        const float* tables = m_face_rows[static_cast<std::size_t>(jj)];
        const float* K = centre ? tables + 7 * width : tables;
        const float* Kp = tables + width;
        const float* Es = tables + 2 * width;
        const float* Kr = centre ? tables + 8 * width : tables + 3 * width;
        const float* T0 = tables + 4 * width;
        const float* T1 = tables + 5 * width;
        const float* Q = tables + 6 * width;
        const float* run_max = m_g.m_chunk_max.data() + static_cast<std::size_t>(p) * m_g.m_chunks;
        const int lo = std::max(0, b - J), hi = std::min(n - 1, b + J);
        constexpr int chunk = GridRaster::chunk;
        for (int c0 = lo; c0 <= hi; c0 = (c0 / chunk + 1) * chunk) {
            const int c1 = std::min(hi, (c0 / chunk + 1) * chunk - 1);
            // The run's highest cell against the least K of its offsets.
            if (!(static_cast<double>(run_max[c0 / chunk]) - Kr[c0 - b + J] > level))
                continue;
            for (int c = c0; c <= c1; ++c) {
                const int j = c - b + J;
                // (Exact heights and K rounded down: no float pad needed here.)
                const double h = row[c];
                if (!(h - K[j] > level)) // over the whole bracket
                    continue;
                // A chord over the whole bracket: first the row tables' bound
                // of vertex_over_chord, which rules most vertices out (the
                // exact test below would: the chord's bound caps the slack part).
                if (whole && Es[j] > -std::numeric_limits<float>::infinity() &&
                    !(h - Kp[j] > level)) {
                    const double over = std::max(h - T0[j] - chord->z0, h - T1[j] - chord->z1) +
                                        Q[j] + 2e-9 * std::fabs(chord->slope) + 1e-11;
                    if (over + Es[j] + std::min(chord->z0, chord->z1) + 1e-12 <= level)
                        continue;
                }
                // Over [s0, s1] only: the vertex at its own distance from it
                // (first against the table's floor of t there: most fail).
                const double da = std::max({0.0, along(c) - s1, s0 - along(c)});
                const double d2 = da * da + dp * dp;
                if (m_fast && !(std::max(h - Kp[j], h - m_g.face_t_floor(d2) + Es[j]) > level))
                    continue;
                const double d = std::sqrt(d2) * (1.0 - 1e-12);
                double slack = h - (prof.t(d) * (1.0 - 1e-12) - 1e-12) + Es[j];
                double v = std::max(h - Kp[j], slack);
                if (!(v > level))
                    continue;
                if (chord && Es[j] > -std::numeric_limits<float>::infinity()) {
                    // The slack blocks' part against the chord itself, not
                    // its lower end: on a slope most vertices near the
                    // contact stay under the chord all along (both bounds
                    // hold: the lesser).
                    const double lower = std::min(chord->z0, chord->z1);
                    const double along_chord = vertex_over_chord(prof, h, along(c), dp, s0, s1 - s0,
                                                                 chord->z0, chord->slope) +
                                               Es[j] + lower;
                    if (along_chord < slack)
                        slack = along_chord;
                    v = std::max(h - Kp[j], slack);
                    if (!(v > level))
                        continue;
                }
                for (int p0 : {p - 1, p}) {
                    if (p0 < 0 || p0 + 1 >= m_g.m_perp_n)
                        continue;
                    for (int a0 : {c - 1, c})
                        if (a0 >= 0 && a0 + 1 < n)
                            add(p0, a0, v);
                }
            }
        }
    }
    // The highest first: a caller raising its level as it goes can stop at
    // the first block that cannot beat it.
    std::sort(out.begin(), out.end(),
              [](const auto& x, const auto& y) { return x.second > y.second; });
}

void GridLineScan::field_block(int block, int& r, int& c) const
{
    const int n = m_g.m_along_n;
    const int p0 = block / n, a0 = block % n;
    if (m_g.m_axis == GridAxis::x) {
        r = p0;
        c = a0;
    } else { // line p0 is column p0; along a counts rows from the south
        c = p0;
        r = n - 2 - a0;
    }
}

} // namespace basso::toolpath
