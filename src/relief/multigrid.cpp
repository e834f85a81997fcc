#include "multigrid.hpp"
#include "row_kernels.hpp"

#include <algorithm>
#include <vector>

#include <omp.h>

namespace basso::relief::detail {

namespace {

// 1/diag with 1/0 := 0, so one branch-free update keeps non-unknowns at 0.
constexpr float inverse_diag[5] = {0.0f, 1.0f, 0.5f, 1.0f / 3.0f, 0.25f};

// Grids below this many cells run on one thread: a parallel region costs more
// than the work there, and far more when the cores are shared.
constexpr int parallel_min_cells = 1 << 16;
bool big(const Grid& g)
{
    return g.rows * g.cols >= parallel_min_cells;
}

// A level this small is solved by many sweeps instead of coarsening further.
constexpr int coarsest_side = 4;
constexpr int coarsest_sweeps = 16;

Grid make_grid(int rows, int cols)
{
    return Grid{rows, cols, cols + 3};
}

// In-image neighbour count of (r, c): the Neumann stencil diagonal.
std::uint8_t neighbours_in_image(const Grid& g, int r, int c)
{
    return static_cast<std::uint8_t>((r > 0) + (r + 1 < g.rows) + (c > 0) + (c + 1 < g.cols));
}

// A coarse cell is an unknown only if all four fine children are: its Dirichlet
// boundary then lies inside the fine one, the coarse operator is stiffer than
// the Galerkin one and the coarse correction never overshoots, which the
// W-cycle needs (with "any child" it diverges on thin, holey masks). Thin parts
// vanish from the coarse grids; Gauss-Seidel alone handles them well.
std::vector<std::uint8_t> coarse_diagonal(const Grid& fine, const std::vector<std::uint8_t>& fd,
                                          const Grid& coarse, bool neumann)
{
    std::vector<std::uint8_t> cd(coarse.size(), 0);
#pragma omp parallel for schedule(dynamic, 8) if (big(coarse))
    for (int r = 0; r < coarse.rows; ++r)
        for (int c = 0; c < coarse.cols; ++c) {
            const std::size_t k = fine.at(2 * r, 2 * c);
            const bool all = fd[k] && fd[k + 1] && fd[k + fine.stride] && fd[k + fine.stride + 1];
            if (all)
                cd[coarse.at(r, c)] = neumann ? neighbours_in_image(coarse, r, c) : 4;
        }
    return cd;
}

// One half-sweep of red-black Gauss-Seidel on the cells with (r + c) % 2 == colour,
// over the unknown spans only (row_kernels.cpp has the row loop).
void relax(const Level& l, std::vector<float>& u, int colour)
{
    const std::ptrdiff_t s = l.grid.stride;
    float* uu = u.data();
    const float* ff = l.f.data();
    const std::uint8_t* dd = l.diag.data();
    row_blocks(l.spans, [&](int r0, int r1) {
        for (int r = r0; r < r1; ++r) {
            const std::size_t row = l.grid.at(r, 0);
            relax_row(uu + row, ff + row, dd + row, s, l.spans.lo[static_cast<std::size_t>(r)],
                      l.spans.hi[static_cast<std::size_t>(r)], (r + colour) & 1);
        }
    });
}

// The first half-sweep from u = 0: red cells get f / diag (their neighbours
// are 0), black cells 0. Saves clearing u before every cycle (outside the
// spans u is never anything but 0).
void relax_from_zero(const Level& l, std::vector<float>& u)
{
    row_blocks(l.spans, [&](int r0, int r1) {
        for (int r = r0; r < r1; ++r) {
            const std::size_t row = l.grid.at(r, 0);
            float* ur = u.data() + row;
            const float* fr = l.f.data() + row;
            const std::uint8_t* dr = l.diag.data() + row;
            const int first = r & 1, hi = l.spans.hi[static_cast<std::size_t>(r)];
            for (int c = l.spans.lo[static_cast<std::size_t>(r)]; c < hi; ++c)
                ur[c] = ((c & 1) == first) ? fr[c] * inverse_diag[dr[c]] : 0.0f;
        }
    });
}

// res = f - A u on unknowns, 0 elsewhere.
void residual(const Level& l, std::vector<float>& res)
{
    const std::ptrdiff_t s = l.grid.stride;
    row_blocks(l.spans, [&](int r0, int r1) {
        for (int r = r0; r < r1; ++r) {
            const std::size_t row = l.grid.at(r, 0);
            const float* u = l.u.data() + row;
            const float* f = l.f.data() + row;
            const std::uint8_t* d = l.diag.data() + row;
            float* out = res.data() + row;
            const int hi = l.spans.hi[static_cast<std::size_t>(r)];
            for (int c = l.spans.lo[static_cast<std::size_t>(r)]; c < hi; ++c) {
                const float au = d[c] * u[c] - (u[c - 1] + u[c + 1] + u[c - s] + u[c + s]);
                out[c] = d[c] ? f[c] - au : 0.0f;
            }
        }
    });
}

// Coarse f = P^T res: weights (1,3,3,1)/4 per direction over fine rows and
// columns 2R-1 .. 2R+2 (the transpose of bilinear cell-centred prolongation).
// Separable: the four fine rows are combined first, then pairs of columns.
void restrict_residual(const Level& fine, Level& coarse)
{
    const Grid& fg = fine.grid;
    row_blocks(coarse.spans, [&](int r0, int r1) {
        std::vector<float> t(static_cast<std::size_t>(fg.stride));
        for (int r = r0; r < r1; ++r) {
            const int lo = coarse.spans.lo[static_cast<std::size_t>(r)],
                      hi = coarse.spans.hi[static_cast<std::size_t>(r)];
            if (lo == hi)
                continue;
            const float* a = fine.r.data() + fg.at(2 * r - 1, -1);
            const float* b = a + fg.stride;
            const float* c = b + fg.stride;
            const float* e = c + fg.stride;
            // t[j] holds fine column j - 1; coarse column cc reads 2cc-1 .. 2cc+2.
            for (int j = 2 * lo; j < 2 * hi + 2; ++j)
                t[j] = 0.25f * (a[j] + e[j]) + 0.75f * (b[j] + c[j]);
            const std::size_t kc = coarse.grid.at(r, 0);
            float* cf = coarse.f.data() + kc;
            const std::uint8_t* cd = coarse.diag.data() + kc;
            for (int cc = lo; cc < hi; ++cc) {
                const float* q = t.data() + 2 * cc;
                const float v = 0.25f * (q[0] + q[3]) + 0.75f * (q[1] + q[2]);
                cf[cc] = cd[cc] ? v : 0.0f;
            }
        }
    });
}

// u += P e: bilinear cell-centred interpolation (9, 3, 3, 1)/16 from the four
// nearest coarse cells; coarse non-unknowns hold 0 (Dirichlet). Neumann:
// beyond the image edge the nearest coarse cell is used (constant extension).
// Rows are blended first (3/4 near + 1/4 far), then each coarse column feeds
// its two fine children.
void prolong_add(const Level& coarse, Level& fine, bool neumann)
{
    const Grid& cg = coarse.grid;
    const Grid& fg = fine.grid;
    const auto far_index = [neumann](int i, int n) {
        const int near = i / 2, far = (i & 1) ? near + 1 : near - 1;
        return neumann ? std::clamp(far, 0, n - 1) : far;
    };
    row_blocks(fine.spans, [&](int r0, int r1) {
        std::vector<float> t(static_cast<std::size_t>(cg.stride));
        for (int r = r0; r < r1; ++r) {
            const int lo = fine.spans.lo[static_cast<std::size_t>(r)] / 2,
                      hi = (fine.spans.hi[static_cast<std::size_t>(r)] + 1) / 2;
            if (lo == hi)
                continue;
            const float* near = coarse.u.data() + cg.at(r / 2, -1);
            const float* far = coarse.u.data() + cg.at(far_index(r, cg.rows), -1);
            // t[j] = coarse column j - 1; coarse column cc reads cc - 1 .. cc + 1.
            for (int j = lo; j < hi + 2; ++j)
                t[j] = 0.75f * near[j] + 0.25f * far[j];
            if (neumann) { // constant extension across the west and east edges
                t[0] = t[1];
                t[static_cast<std::size_t>(cg.cols) + 1] = t[static_cast<std::size_t>(cg.cols)];
            }
            const std::size_t row = fg.at(r, 0);
            float* ur = fine.u.data() + row;
            const std::uint8_t* dr = fine.diag.data() + row;
            const float* tc = t.data() + 1; // tc[cc] = coarse column cc
            for (int cc = lo; cc < hi; ++cc) {
                const int c = 2 * cc;
                ur[c] += dr[c] ? 0.75f * tc[cc] + 0.25f * tc[cc - 1] : 0.0f;
                if (c + 1 < fg.cols)
                    ur[c + 1] += dr[c + 1] ? 0.75f * tc[cc] + 0.25f * tc[cc + 1] : 0.0f;
            }
        }
    });
}

// Neumann: mirror the residual into the ghost cells the restriction reads, so
// that restriction stays the exact transpose of the clamped prolongation.
// A ghost beyond an odd-sized edge belongs to no fine child and stays 0.
void mirror_ghosts(const Grid& g, std::vector<float>& res)
{
    const auto copy_row = [&](int to, int from) {
        std::copy_n(res.begin() + static_cast<std::ptrdiff_t>(g.at(from, -1)), g.cols + 2,
                    res.begin() + static_cast<std::ptrdiff_t>(g.at(to, -1)));
    };
    for (int r = 0; r < g.rows; ++r) {
        res[g.at(r, -1)] = res[g.at(r, 0)];
        if (g.cols % 2 == 0)
            res[g.at(r, g.cols)] = res[g.at(r, g.cols - 1)];
    }
    copy_row(-1, 0);
    if (g.rows % 2 == 0)
        copy_row(g.rows, g.rows - 1);
}

// Subtracts the mean over the unknowns.
void remove_mean(const Level& l, std::vector<float>& v)
{
    const auto rows = [&](int r0, int r1, auto&& op) {
        for (int r = r0; r < r1; ++r) {
            const std::size_t row = l.grid.at(r, 0);
            for (int c = l.spans.lo[static_cast<std::size_t>(r)];
                 c < l.spans.hi[static_cast<std::size_t>(r)]; ++c)
                if (l.diag[row + static_cast<std::size_t>(c)])
                    op(v[row + static_cast<std::size_t>(c)]);
        }
    };
    const double sum = row_blocks_sum(l.spans, [&](int r0, int r1) {
        double s = 0.0;
        rows(r0, r1, [&](float x) { s += x; });
        return s;
    });
    const double n = row_blocks_sum(l.spans, [&](int r0, int r1) {
        double k = 0.0;
        rows(r0, r1, [&](float) { k += 1.0; });
        return k;
    });
    if (n == 0.0)
        return;
    const float mean = static_cast<float>(sum / n);
    row_blocks(l.spans, [&](int r0, int r1) { rows(r0, r1, [&](float& x) { x -= mean; }); });
}

} // namespace

std::vector<std::uint8_t> fine_diagonal(const Grid& grid, std::span<const std::uint8_t> mask,
                                        bool neumann)
{
    std::vector<std::uint8_t> d(grid.size(), 0);
#pragma omp parallel for schedule(dynamic, 8) if (big(grid))
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.cols; ++c)
            if (mask[static_cast<std::size_t>(r) * grid.cols + c])
                d[grid.at(r, c)] = neumann ? neighbours_in_image(grid, r, c) : 4;
    return d;
}

Multigrid::Multigrid(const Grid& fine, std::vector<std::uint8_t> fine_diag, bool neumann,
                     int smoothing_sweeps)
    : m_neumann(neumann), m_sweeps(std::max(1, smoothing_sweeps))
{
    m_levels.push_back(Level{fine, std::move(fine_diag), {}, {}, {}, {}});
    while (std::max(m_levels.back().grid.rows, m_levels.back().grid.cols) > coarsest_side) {
        const Level& f = m_levels.back();
        const Grid g = make_grid((f.grid.rows + 1) / 2, (f.grid.cols + 1) / 2);
        std::vector<std::uint8_t> d = coarse_diagonal(f.grid, f.diag, g, neumann);
        m_levels.push_back(Level{g, std::move(d), {}, {}, {}, {}});
    }
    for (Level& l : m_levels) {
        l.spans =
            make_spans(l.diag.data(), l.grid.rows, l.grid.cols, l.grid.stride, parallel_min_cells);
        l.u.assign(l.grid.size(), 0.0f);
        l.f.assign(l.grid.size(), 0.0f);
        if (&l != &m_levels.back())
            l.r.assign(l.grid.size(), 0.0f);
    }
}

const std::vector<float>& Multigrid::apply()
{
    Level& top = m_levels.front();
    cycle(0, true);
    if (m_neumann)
        remove_mean(top, top.u);
    return top.u;
}

void Multigrid::cycle(std::size_t level, bool zero_start)
{
    Level& l = m_levels[level];
    if (zero_start)
        relax_from_zero(l, l.u);
    else
        relax(l, l.u, 0);
    if (level + 1 == m_levels.size()) {
        // Neumann: the coarsest operator is singular; projecting out the
        // constant keeps its mode from swamping float precision (and keeps the
        // map symmetric: Pi S Pi).
        if (m_neumann)
            remove_mean(l, l.f);
        // R B R B ... R reads the same backwards: a symmetric approximate solve
        // (the first R was done above).
        for (int i = 0; i < coarsest_sweeps; ++i) {
            relax(l, l.u, 1);
            relax(l, l.u, 0);
        }
        if (m_neumann)
            remove_mean(l, l.u);
        return;
    }
    relax(l, l.u, 1);
    for (int i = 1; i < m_sweeps; ++i) {
        relax(l, l.u, 0);
        relax(l, l.u, 1);
    }
    residual(l, l.r);
    if (m_neumann)
        mirror_ghosts(l.grid, l.r);
    Level& c = m_levels[level + 1];
    restrict_residual(l, c);
    cycle(level + 1, true);
    // W-cycle: a second coarse iteration u += B(f - Au) makes the coarse solve
    // nearly exact at about twice the (small) coarse cost; 2B - BAB stays symmetric.
    if (level + 2 < m_levels.size())
        for (int i = 1; i < m_gamma; ++i)
            cycle(level + 1, false);
    prolong_add(c, l, m_neumann);
    // Post-smoothing in the reverse colour order: the adjoint of the pre-smoother.
    for (int i = 0; i < m_sweeps; ++i) {
        relax(l, l.u, 1);
        relax(l, l.u, 0);
    }
}

} // namespace basso::relief::detail
