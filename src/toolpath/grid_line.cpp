#include "basso/toolpath/grid_line.hpp"

#include "basso/core/simd_clones.hpp"

#include "basso/toolpath/grid_line_scan.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace basso::toolpath {

namespace detail {

/// F[a] = max over k in [-w, w] of row[a + k] - lift[k + w] (cells a + k of
/// the row only, 0 <= a + k < n), A[a] = the largest such k, for a in
/// [a0, a1), in float: twice the vector width of double. The caller pads F
/// into an upper bound (GridRaster's m_pad) and widens the row ranges around
/// A by two cells for ties the float scan decided by rounding
/// (GridLineScan::row_range). Built for every vector width the processor
/// has: this scan is most of the work of a grid line.
BASSO_SIMD_CLONES void row_maxima(const float* row, int n, int a0, int a1, const float* lift, int w,
                                  float* F, float* A)
{
    for (int a = a0; a < a1; ++a) {
        F[a] = -std::numeric_limits<float>::infinity();
        A[a] = 0.0f;
    }
    for (int k = -w; k <= w; ++k) {
        const float t = lift[k + w];
        const float kf = static_cast<float>(k);
        const int lo = std::max(a0, -k), hi = std::min(a1, n - k);
        const float* src = row + k;
        for (int a = lo; a < hi; ++a) {
            const float v = src[a] - t;
            const bool win = v >= F[a]; // NaN never wins; >=: the largest k among ties
            F[a] = win ? v : F[a];
            A[a] = win ? kf : A[a];
        }
    }
}

/// For b in [1, n): v = max(F[b - 1], F[b]) + pad (double); where v > top[b],
/// second[b] = top[b], top[b] = v and row[b] = jj (the row's index, exact in
/// a double: so that the loop runs in one vector width), else second[b] =
/// max(second[b], v).
BASSO_SIMD_CLONES void raise_tops(const float* F, int n, double pad, double jj, double* top,
                                  double* second, double* row)
{
    for (int b = 1; b < n; ++b) {
        const double v = static_cast<double>(std::max(F[b - 1], F[b])) + pad;
        const bool win = v > top[b];
        second[b] = win ? top[b] : std::max(second[b], v);
        top[b] = win ? v : top[b];
        row[b] = win ? jj : row[b];
    }
}

} // namespace detail

namespace {
constexpr double minus_inf = GridLineScan::minus_inf;
constexpr double plus_inf = -minus_inf;
/// Relative widening of the squared distances in the row tables (see lift_tables).
constexpr double table_slack = 1e-12;
} // namespace

GridRaster::GridRaster(const DropCutter& drop, GridAxis axis) : m_drop(drop), m_axis(axis)
{
    const HeightField& f = drop.relief();
    m_px = f.pixel();
    if (axis == GridAxis::x) {
        m_along_n = f.cols();
        m_perp_n = f.rows();
        m_data = f.heights().data();
    } else {
        m_along_n = f.rows();
        m_perp_n = f.cols();
        m_transposed.resize(f.size());
        const int rows = f.rows(), cols = f.cols();
        // On all threads, as the scans below (2.2 M cells at 1600 px).
#pragma omp parallel for schedule(static)
        for (int c = 0; c < cols; ++c)
            for (int r = 0; r < rows; ++r)
                m_transposed[static_cast<std::size_t>(c) * m_along_n + (rows - 1 - r)] = f.at(r, c);
        m_data = m_transposed.data();
    }
    // A float row maximum h - t is off by at most half an ulp of its
    // magnitude (t is rounded down): pad by a few ulps of the largest one.
    const double radius = drop.cutter().radius();
    const float* heights = f.heights().data();
    const auto n = static_cast<std::ptrdiff_t>(f.size());
    double largest = radius + 1.0;
    bool finite = true;
#pragma omp parallel for schedule(static) reduction(max : largest) reduction(&& : finite)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const float h = heights[k];
        if (std::isfinite(h))
            largest = std::max(largest, std::fabs(static_cast<double>(h)) + radius);
        else
            finite = false;
    }
    m_finite = finite;
    m_pad = 4.0 * std::numeric_limits<float>::epsilon() * largest;
    m_chunks = (m_along_n + chunk - 1) / chunk;
    m_chunk_max.assign(static_cast<std::size_t>(m_chunks) * static_cast<std::size_t>(m_perp_n),
                       -std::numeric_limits<float>::infinity());
#pragma omp parallel for schedule(static)
    for (int i = 0; i < m_perp_n; ++i) {
        const float* line = m_data + static_cast<std::size_t>(i) * m_along_n;
        float* out = m_chunk_max.data() + static_cast<std::size_t>(i) * m_chunks;
        for (int a = 0; a < m_along_n; ++a)
            out[a / chunk] = std::max(out[a / chunk], line[a]);
    }
    grid_tables();
}

void GridRaster::grid_tables()
{
    // Every row a line on the grid can tabulate lies within its reach plus a
    // pixel and a half (GridLineScan's rows and face_tables' lines).
    const double px = m_px, reach = std::sqrt(m_drop.reach2());
    const morph::TriangleDrop* tri = m_drop.triangles();
    const double wide = std::max(reach, tri ? tri->profile().radius() : 0.0) + 2.0 * px;
    m_grid_k = static_cast<int>(std::ceil(wide / px)) + 1;
    for (int k = -m_grid_k; k <= m_grid_k; ++k)
        GridLineScan::add_lift_row(*this, grid_offset(k), m_grid_rows);
    if (!tri)
        return;
    // Entry i bounds t over d2 in [i, i + 1) steps: t at the step's start,
    // a little nearer (t is non-decreasing; the margins absorb the rounding
    // of the caller's sqrt and of t itself).
    const morph::ContactProfile& prof = tri->profile();
    constexpr int steps = 1 << 14;
    const double r2 = prof.radius() * prof.radius();
    m_t_floor_scale = steps / r2;
    m_t_floor.resize(steps + 1);
    for (int i = 0; i <= steps; ++i) {
        const double d = std::sqrt(i / m_t_floor_scale) * (1.0 - 1e-9);
        m_t_floor[static_cast<std::size_t>(i)] = prof.t(d) * (1.0 - 1e-12) - 1e-12 - 1e-14;
    }
    m_grid_rows.J = GridLineScan::face_offsets(*this);
    for (int k = -m_grid_k; k <= m_grid_k; ++k) {
        const double w[3] = {grid_offset(k - 1), grid_offset(k), grid_offset(k + 1)};
        GridLineScan::add_face_row(*this, w, true, true, m_grid_rows);
    }
}

int GridRaster::line_at(double perp_mm) const noexcept
{
    const double u = std::round(perp_mm / m_px - 0.5);
    if (!(u >= 0.0 && u < m_perp_n))
        return -1;
    const int i = m_axis == GridAxis::x ? m_perp_n - 1 - static_cast<int>(u) : static_cast<int>(u);
    return perp_of(i) == perp_mm ? i : -1;
}

double GridRaster::perp_of(int i) const noexcept
{
    // The very expressions DropCutter::at uses for a cell's centre.
    return m_axis == GridAxis::x ? (m_perp_n - i - 0.5) * m_px : (i + 0.5) * m_px;
}

double GridRaster::line_coord(int i) const noexcept
{
    return perp_of(i);
}

} // namespace basso::toolpath

namespace basso::toolpath {

GridLineScan::GridLineScan(const GridRaster& g, double perp_mm, bool fast)
    : m_g(g), m_perp(perp_mm), m_line(g.line_at(perp_mm)), m_fast(fast), m_tri(g.m_drop.triangles())
{
    m_faces_cover = m_tri && g.m_drop.relief().rows() > 1 && g.m_drop.relief().cols() > 1;
    // The rows (lines of cells) whose centres can lie within reach: index u
    // counts them in increasing perpendicular coordinate, centre (u + 0.5) px.
    const double px = g.m_px, reach = std::sqrt(g.m_drop.reach2());
    const double u_lo = std::max(0.0, std::floor((perp_mm - reach) / px - 0.5) - 1.0);
    const double u_hi = std::min(static_cast<double>(g.m_perp_n - 1),
                                 std::ceil((perp_mm + reach) / px - 0.5) + 1.0);
    int p_lo = g.m_perp_n, p_hi = -1;
    for (double u = u_lo; u <= u_hi; u += 1.0) {
        const int p =
            g.m_axis == GridAxis::y ? static_cast<int>(u) : g.m_perp_n - 1 - static_cast<int>(u);
        const double dp = g.perp_of(p) - perp_mm;
        if (dp * dp * (1.0 - table_slack) <= g.m_drop.reach2()) {
            p_lo = std::min(p_lo, p);
            p_hi = std::max(p_hi, p);
        }
    }
    m_p0 = p_lo;
    m_rows = std::max(0, p_hi - p_lo + 1);
    m_dperp.resize(static_cast<std::size_t>(m_rows));
    for (int jj = 0; jj < m_rows; ++jj)
        m_dperp[static_cast<std::size_t>(jj)] = g.perp_of(m_p0 + jj) - perp_mm;
    lift_tables();
    row_scans();
    bracket_bounds();
    if (m_faces_cover)
        face_tables();
}

void GridLineScan::row_scans()
{
    // Rows are scanned in chunks of centres. A chunk of a row is skipped (F =
    // -inf: the row never wins there) when no cell of the row can reach the
    // drop-cutter's lower bound anywhere in the chunk's brackets:
    //   a cell of row jj g cells (along) beyond the chunk's brackets is at
    //   least sqrt((g px)^2 + dp^2) from every point of them, so it
    //   contributes at most its height minus the row table's t at g;
    //   in bracket b (between centres b - 1 and b) the nearest row's cells
    //   b - 1 and b are within sqrt(px^2 + dp_near^2) of every point, so the
    //   drop there is >= max(h(b - 1), h(b)) - t(that distance).
    // The first and last chunk (brackets beyond the end centres) are always scanned.
    const int n = m_g.m_along_n;
    m_F.assign(static_cast<std::size_t>(m_rows) * n, -std::numeric_limits<float>::infinity());
    m_A.assign(m_F.size(), 0.0f);
    if (m_rows == 0)
        return;
    constexpr int chunk = 32;
    const int chunks = (n + chunk - 1) / chunk;
    const double px = m_g.m_px, r2 = m_g.m_drop.reach2();
    int near = 0;
    for (int jj = 1; jj < m_rows; ++jj)
        if (std::fabs(m_dperp[static_cast<std::size_t>(jj)]) <
            std::fabs(m_dperp[static_cast<std::size_t>(near)]))
            near = jj;
    const double dn = m_dperp[static_cast<std::size_t>(near)];
    const double reach_near2 = (px * px + dn * dn) * (1.0 + table_slack);
    // Per chunk: the lower bound of the drop over its brackets (-inf: scan all rows).
    std::vector<double> low(static_cast<std::size_t>(chunks), minus_inf);
    if (reach_near2 <= r2 && chunks > 2) {
        const double t_near = m_g.m_drop.lift_at(reach_near2) + 1e-12;
        const float* hn = m_g.m_data + static_cast<std::size_t>(m_p0 + near) * n;
        for (int c = 1; c + 1 < chunks; ++c) {
            double lo = plus_inf;
            for (int b = c * chunk; b <= std::min(n - 1, (c + 1) * chunk); ++b) {
                const double h =
                    std::max(static_cast<double>(hn[b - 1]), static_cast<double>(hn[b]));
                lo = std::min(lo, std::isnan(h) ? minus_inf : h - t_near);
            }
            low[static_cast<std::size_t>(c)] = lo;
        }
    }
    for (int jj = 0; jj < m_rows; ++jj) {
        const std::size_t j = static_cast<std::size_t>(jj);
        const int w = m_half[j];
        const float* row = m_g.m_data + static_cast<std::size_t>(m_p0 + jj) * n;
        const float* lift = m_lift[j];
        const float* runs =
            m_g.m_chunk_max.data() + static_cast<std::size_t>(m_p0 + jj) * m_g.m_chunks;
        int run_start = 0;
        auto flush = [&](int end) {
            if (end > run_start)
                detail::row_maxima(row, n, run_start, end, lift, w, m_F.data() + j * n,
                                   m_A.data() + j * n);
        };
        for (int c = 0; c < chunks; ++c) {
            const int a0 = c * chunk, a1 = std::min(n, a0 + chunk);
            bool skip = false;
            if (low[static_cast<std::size_t>(c)] > minus_inf) {
                // A cell g cells beyond the chunk's brackets is >= g cells
                // from every point of them: lift[g + w] (rounded down) at least.
                // First the cheap bound: the highest cell of the runs around,
                // less lift[w] (the least of them), decides most chunks.
                const int lo = std::max(0, a0 - w - 1), hi = std::min(n - 1, a1 + w);
                float highest = -std::numeric_limits<float>::infinity();
                for (int r = lo / GridRaster::chunk; r <= hi / GridRaster::chunk; ++r)
                    highest = std::max(highest, runs[r]);
                if (m_fast && highest - lift[w] + m_g.m_pad < low[static_cast<std::size_t>(c)]) {
                    flush(a0);
                    run_start = a1;
                    continue;
                }
                double top = minus_inf;
                for (int a = lo; a <= hi; ++a) {
                    const int gap = a < a0 - 1 ? a0 - 1 - a : a > a1 ? a - a1 : 0;
                    if (gap <= w && row[a] - lift[gap + w] > top) // NaN never counts
                        top = row[a] - lift[gap + w];
                }
                skip = top + m_g.m_pad < low[static_cast<std::size_t>(c)];
            }
            if (skip) {
                flush(a0);
                run_start = a1;
            }
        }
        flush(n);
    }
}

double GridLineScan::table_offset(int p) const
{
    return m_line >= 0 ? m_g.grid_offset(p - m_line) : m_g.perp_of(p) - m_perp;
}

void GridLineScan::add_lift_row(const GridRaster& g, double dp, detail::GridRowTables& tables)
{
    // The offset tables may be off by a rounding step from at()'s arithmetic
    // (and a line on the grid takes its rows' offsets from whole cells):
    // taking t a little low and the rim a little wide keeps the row maxima
    // upper bounds, which is all the pruning needs.
    const double px = g.m_px, r2 = g.m_drop.reach2();
    auto d2_of = [&](int k) { return ((k * px) * (k * px) + dp * dp) * (1.0 - table_slack); };
    int w = 0;
    while (d2_of(w + 1) <= r2)
        ++w;
    tables.half.push_back(w);
    tables.lift_at.push_back(tables.lift.size());
    for (int k = -w; k <= w; ++k) {
        const double t = g.m_drop.lift_at(std::min(d2_of(k), r2));
        float tf = static_cast<float>(t);
        if (tf > t)
            tf = std::nextafter(tf, -std::numeric_limits<float>::infinity());
        tables.lift.push_back(tf);
    }
}

void GridLineScan::lift_tables()
{
    // A line on the grid looks its rows up in the raster's tables; the rest
    // are built here, then pointed at (m_own no longer grows).
    m_half.assign(static_cast<std::size_t>(m_rows), 0);
    m_lift.assign(static_cast<std::size_t>(m_rows), nullptr);
    std::vector<std::size_t> own(static_cast<std::size_t>(m_rows), 0);
    const detail::GridRowTables& grid = m_g.m_grid_rows;
    for (int jj = 0; jj < m_rows; ++jj) {
        const std::size_t j = static_cast<std::size_t>(jj);
        const int k = m_line >= 0 ? m_p0 + jj - m_line : 0;
        if (m_fast && m_line >= 0 && std::abs(k) <= m_g.m_grid_k) {
            const std::size_t i = static_cast<std::size_t>(k + m_g.m_grid_k);
            m_half[j] = grid.half[i];
            m_lift[j] = grid.lift_row(i);
            continue;
        }
        own[j] = m_own.half.size();
        add_lift_row(m_g, table_offset(m_p0 + jj), m_own);
        m_half[j] = m_own.half.back();
    }
    for (std::size_t j = 0; j < own.size(); ++j)
        if (!m_lift[j])
            m_lift[j] = m_own.lift_row(own[j]);
}

void GridLineScan::bracket_bounds()
{
    // Every contribution is monotone inside a bracket, so a row's best there
    // is at one of its ends (beyond the first / last centre: at that centre):
    // bound(jj, b). Row by row, so that the scan runs along memory.
    // The first of equal rows wins, as at() scans them; the highest bound
    // of the others lets at() skip them all at once.
    const int n = m_g.m_along_n;
    std::vector<double> top(static_cast<std::size_t>(n + 1), minus_inf);
    std::vector<double> row(static_cast<std::size_t>(n + 1), -1.0);
    m_second.assign(static_cast<std::size_t>(n + 1), minus_inf);
    for (int jj = 0; jj < m_rows; ++jj) {
        detail::raise_tops(m_F.data() + static_cast<std::size_t>(jj) * n, n, m_g.m_pad, jj,
                           top.data(), m_second.data(), row.data());
        for (int b : {0, n}) { // beyond the end centres: the one centre
            if (b == n && n == 0)
                continue;
            const std::size_t i = static_cast<std::size_t>(b);
            const double v = bound(jj, b);
            const bool win = v > top[i];
            m_second[i] = win ? top[i] : std::max(m_second[i], v);
            top[i] = win ? v : top[i];
            row[i] = win ? jj : row[i];
        }
    }
    m_top.assign(row.begin(), row.end());
}

int GridLineScan::bracket_of(double s) const
{
    const double a = std::floor(s / m_g.m_px - 0.5);
    return static_cast<int>(std::clamp(a, -1.0, static_cast<double>(m_g.m_along_n - 1))) + 1;
}

void GridLineScan::row_range(int jj, int b, int& lo, int& hi) const
{
    // The row's winner moves monotonically with s: inside the bracket it lies
    // between the winners at its ends (two extra cells each side absorb ties
    // the float scan decided by rounding); a missing end leaves that side open.
    const int n = m_g.m_along_n;
    const int w = m_half[static_cast<std::size_t>(jj)];
    const int a0 = b - 1, a1 = b;
    lo = a0 >= 0 ? (std::isfinite(F(jj, a0)) ? a0 + A(jj, a0) - 2 : a0 - w - 1) : 0;
    hi = a1 < n ? (std::isfinite(F(jj, a1)) ? a1 + A(jj, a1) + 2 : a1 + w + 1) : n - 1;
    lo = std::max(lo, 0);
    hi = std::min(hi, n - 1);
}

GridLineScan::Hit GridLineScan::at(double s, double lift) const
{
    const int b = bracket_of(s);
    const int first = m_top[static_cast<std::size_t>(b)];
    Hit best;
    if (first >= 0)
        scan_row(first, b, s, best);
    if (m_second[static_cast<std::size_t>(b)] > best.z) // else no other row can beat it
        for (int jj = 0; jj < m_rows; ++jj)
            if (bound(jj, b) > best.z && jj != first)
                scan_row(jj, b, s, best);
    if (m_tri) {
        // The faces only where they beat the vertices (DropCutter::at); in a
        // bracket the row tables cover, only the blocks they let through.
        const Vec3 q = point(s, 0.0);
        morph::TriangleDrop::Contact c{best.z, {}};
        double unsolved = minus_inf; // a bound of the faces left unsolved for the lift
        if (tabled(b, s, s)) {
            thread_local std::vector<std::pair<int, double>> blocks;
            // Faces that cannot beat the vertices by more than the bounds'
            // rounding (TriangleDrop::bound_tie), or by more than the lift
            // allowed, are not solved.
            const double skip = std::max(morph::TriangleDrop::bound_tie, lift);
            blocks_above(b, s, s, best.z + skip, blocks);
            for (const auto& [k, top] : blocks) {
                if (!(top > c.z + skip)) // highest bound first: no later block beats c
                    break;
                int r = 0, col = 0;
                field_block(k, r, col);
                m_tri->above_block(r, col, q.x, q.y, c);
            }
            // Every face left is under c.z + lift and under the bracket's
            // largest bound: with a lift, z over them all.
            if (lift > morph::TriangleDrop::bound_tie)
                unsolved = std::min(c.z + lift, m_FBtop[static_cast<std::size_t>(b)]);
        } else {
            c = m_tri->above(q.x, q.y, best.z);
        }
        if (c.face.r >= 0) {
            best.z = c.z;
            best.face = c.face;
        }
        if (unsolved > best.z) {
            best.lift = unsolved - best.z;
            best.z = unsolved;
        }
    }
    if (!std::isfinite(best.z))
        return {m_g.m_drop.floor_z(), -1, -1, {}};
    return best;
}

void GridLineScan::scan_row(int jj, int b, double s, Hit& best) const
{
    int lo = 0, hi = 0;
    row_range(jj, b, lo, hi);
    const int p = m_p0 + jj;
    const float* row = m_g.m_data + static_cast<std::size_t>(p) * m_g.m_along_n;
    const double dp = m_dperp[static_cast<std::size_t>(jj)];
    const double r2 = m_g.m_drop.reach2();
    for (int a = lo; a <= hi; ++a) {
        const double h = row[a];
        if (!(h > best.z))
            continue;
        // The very arithmetic of DropCutter::at.
        const double da = along(a) - s;
        const double d2 = da * da + dp * dp;
        if (d2 > r2)
            continue;
        const double v = h - m_g.m_drop.lift_at(d2);
        if (v > best.z)
            best = {v, p, a, {}};
    }
}

double GridLineScan::contribution(int p, int a, double s) const
{
    if (p < 0)
        return m_g.m_drop.floor_z();
    const double h = m_g.m_data[static_cast<std::size_t>(p) * m_g.m_along_n + a];
    const double da = along(a) - s, dp = m_g.perp_of(p) - m_perp;
    const double d2 = da * da + dp * dp;
    if (!(h > minus_inf) || d2 > m_g.m_drop.reach2())
        return minus_inf;
    return h - m_g.m_drop.lift_at(d2);
}

double GridLineScan::winner(const Hit& h, double s) const
{
    if (h.face.r < 0)
        return contribution(h.p, h.a, s);
    const Vec3 q = point(s, 0.0);
    return m_tri->face_at(h.face, q.x, q.y);
}

Vec3 GridLineScan::point(double s, double z) const
{
    const double c = m_perp;
    return m_g.m_axis == GridAxis::x ? Vec3{s, c, z} : Vec3{c, s, z};
}

} // namespace basso::toolpath
