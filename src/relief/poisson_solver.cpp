#include "basso/relief/poisson_solver.hpp"

#include "basso/core/error.hpp"
#include "multigrid.hpp"
#include "row_spans.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace basso::relief {

using detail::Grid;

namespace {

using detail::RowSpans;

// Sum of op(k) over the unknown spans (background columns are 0 in every
// solver array, so they add nothing); op must be a pure per-cell function.
template <class Op> double span_sum(const Grid& g, const RowSpans& spans, Op&& op)
{
    return detail::row_blocks_sum(spans, [&](int r0, int r1) {
        double acc = 0.0;
        for (int r = r0; r < r1; ++r) {
            const std::size_t k0 = g.at(r, 0);
            const int lo = spans.lo[static_cast<std::size_t>(r)],
                      hi = spans.hi[static_cast<std::size_t>(r)];
#pragma omp simd reduction(+ : acc)
            for (int c = lo; c < hi; ++c)
                acc += op(k0 + static_cast<std::size_t>(c));
        }
        return acc;
    });
}

// q = A p with A = -Δ (the stencil diagonal d, 0 off the unknowns); returns p.q.
double apply_operator(const Grid& g, const RowSpans& spans, const std::vector<std::uint8_t>& d,
                      const std::vector<double>& p, std::vector<double>& q)
{
    const std::size_t s = static_cast<std::size_t>(g.stride);
    return span_sum(g, spans, [&](std::size_t k) {
        const double v = d[k] * p[k] - (p[k - 1] + p[k + 1] + p[k - s] + p[k + s]);
        q[k] = d[k] ? v : 0.0;
        return p[k] * q[k];
    });
}

// Removes the mean over the unknowns: the Neumann problem's null space.
double remove_mean(const std::vector<std::uint8_t>& d, std::vector<double>& v, std::size_t unknowns)
{
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(v.size());
    double sum = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : sum)
    for (std::ptrdiff_t k = 0; k < n; ++k)
        sum += v[k];
    const double mean = sum / static_cast<double>(unknowns);
#pragma omp parallel for schedule(dynamic, 1 << 15)
    for (std::ptrdiff_t k = 0; k < n; ++k)
        if (d[k])
            v[k] -= mean;
    return mean;
}

} // namespace

struct PoissonSolver::Impl {
    Grid grid;
    bool neumann = false;
    std::size_t unknowns = 0;
    SolverOptions options;
    detail::Multigrid multigrid;

    Impl(const Grid& g, std::span<const std::uint8_t> mask, bool neu, std::size_t n,
         SolverOptions opt)
        : grid(g), neumann(neu), unknowns(n), options(opt),
          multigrid(g, detail::fine_diagonal(g, mask, neu), neu, opt.smoothing_sweeps)
    {
    }
    const std::vector<std::uint8_t>& diag() const { return multigrid.fine_diag(); }

    template <class T> std::vector<double> padded_rhs(std::span<const T> f, double& shift) const;
    template <class T>
    SolveReport solve(std::span<const T> f, std::span<T> u, const Progress& progress);
    template <class B>
    SolveReport conjugate_gradients(std::vector<double>& r, std::vector<double>& x,
                                    const Progress& progress, B&& b_at);
};

// b = -f on the unknowns (A = -Δ), checked finite; Neumann: made compatible
// (b = -f - shift, shift = the mean of -f).
template <class T>
std::vector<double> PoissonSolver::Impl::padded_rhs(std::span<const T> f, double& shift) const
{
    const std::size_t n = static_cast<std::size_t>(grid.rows) * grid.cols;
    if (f.size() != n)
        throw InputError("poisson solver", "right-hand side has " + std::to_string(f.size()) +
                                               " values, the mask " + std::to_string(n));
    std::vector<double> b(grid.size(), 0.0);
    const auto& d = diag();
    bool finite = true;
#pragma omp parallel for schedule(dynamic, 8) reduction(&& : finite)
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.cols; ++c) {
            const std::size_t k = grid.at(r, c);
            if (!d[k])
                continue;
            const double v = f[static_cast<std::size_t>(r) * grid.cols + c];
            finite = finite && std::isfinite(v);
            b[k] = -v;
        }
    if (!finite)
        throw NumericalError("poisson solver: the right-hand side is not finite");
    shift = neumann ? remove_mean(d, b, unknowns) : 0.0;
    return b;
}

// r: b on entry, the recursive residual on return. b_at(row, col) gives b
// again for the true residual at the end (b itself is not kept: 8 bytes/pixel).
// The multigrid right-hand side (float r) is written by the r update itself.
template <class B>
SolveReport PoissonSolver::Impl::conjugate_gradients(std::vector<double>& r, std::vector<double>& x,
                                                     const Progress& progress, B&& b_at)
{
    SolveReport report{0, 0.0, multigrid.levels(), neumann};
    const RowSpans& spans = multigrid.fine_spans();
    std::vector<float>& mg_rhs = multigrid.rhs();
    const double b_norm = std::sqrt(span_sum(grid, spans, [&](std::size_t k) {
        mg_rhs[k] = static_cast<float>(r[k]);
        return r[k] * r[k];
    }));
    x.assign(grid.size(), 0.0);
    if (b_norm == 0.0)
        return report;
    std::vector<double> p(grid.size(), 0.0), q(grid.size(), 0.0);
    double rz = 0.0;
    {
        const std::vector<float>& z = multigrid.apply();
        rz = span_sum(grid, spans, [&](std::size_t k) {
            p[k] = z[k];
            return r[k] * z[k];
        });
    }
    const double log_tol = std::log(options.tolerance);
    for (int it = 1;; ++it) {
        const double pq = apply_operator(grid, spans, diag(), p, q);
        if (!(pq > 0.0) || !std::isfinite(rz))
            throw NumericalError("poisson solver: conjugate gradients broke down");
        const double step = rz / pq;
        const double rr = span_sum(grid, spans, [&](std::size_t k) {
            x[k] += step * p[k];
            r[k] -= step * q[k];
            mg_rhs[k] = static_cast<float>(r[k]);
            return r[k] * r[k];
        });
        const double rel = std::sqrt(rr) / b_norm;
        report.iterations = it;
        report.relative_residual = rel;
        progress.update("relief: solve", std::log(std::max(rel, 1e-300)) / log_tol);
        if (rel <= options.tolerance)
            break;
        if (it >= options.max_iterations || !std::isfinite(rel))
            throw NumericalError("poisson solver: no convergence after " + std::to_string(it) +
                                 " iterations (relative residual " + std::to_string(rel) + ")");
        const std::vector<float>& z = multigrid.apply();
        const double rz_new = span_sum(grid, spans, [&](std::size_t k) { return r[k] * z[k]; });
        const double beta = rz_new / rz;
        rz = rz_new;
        span_sum(grid, spans, [&](std::size_t k) {
            p[k] = z[k] + beta * p[k];
            return 0.0;
        });
    }
    // The recursive residual drifts from the true one; report the true one.
    apply_operator(grid, spans, diag(), x, q);
    const double rr = detail::row_blocks_sum(spans, [&](int r0, int r1) {
        double acc = 0.0;
        for (int row = r0; row < r1; ++row)
            for (int c = spans.lo[static_cast<std::size_t>(row)];
                 c < spans.hi[static_cast<std::size_t>(row)]; ++c) {
                const std::size_t k = grid.at(row, c);
                const double e = diag()[k] ? b_at(row, c) - q[k] : 0.0;
                acc += e * e;
            }
        return acc;
    });
    report.relative_residual = std::sqrt(rr) / b_norm;
    progress.done("relief: solve");
    return report;
}

template <class T>
SolveReport PoissonSolver::Impl::solve(std::span<const T> f, std::span<T> u,
                                       const Progress& progress)
{
    if (u.size() != f.size())
        throw InputError("poisson solver", "solution has " + std::to_string(u.size()) +
                                               " values, the right-hand side " +
                                               std::to_string(f.size()));
    std::vector<double> x;
    SolveReport report;
    {
        double shift = 0.0;
        std::vector<double> r = padded_rhs(f, shift);
        report = conjugate_gradients(r, x, progress, [&](int row, int c) {
            return -static_cast<double>(f[static_cast<std::size_t>(row) * grid.cols + c]) - shift;
        });
    }
    if (neumann)
        remove_mean(diag(), x, unknowns);
#pragma omp parallel for schedule(dynamic, 8)
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.cols; ++c)
            u[static_cast<std::size_t>(r) * grid.cols + c] = static_cast<T>(x[grid.at(r, c)]);
    return report;
}

namespace {

std::size_t count_and_check(const std::vector<std::uint8_t>& mask, int rows, int cols)
{
    if (rows < 1 || cols < 1 ||
        mask.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols))
        throw InputError("poisson solver", "mask of " + std::to_string(mask.size()) +
                                               " values for a " + std::to_string(rows) + "x" +
                                               std::to_string(cols) + " grid");
    std::size_t n = 0;
    for (std::uint8_t m : mask)
        n += m != 0;
    return n;
}

} // namespace

PoissonSolver::PoissonSolver(const std::vector<std::uint8_t>& mask, int rows, int cols,
                             SolverOptions options)
{
    const std::size_t n = count_and_check(mask, rows, cols);
    const bool neumann = n == mask.size();
    m_impl = std::make_unique<Impl>(Grid{rows, cols, cols + 3}, mask, neumann, n, options);
}

PoissonSolver::~PoissonSolver() = default;
PoissonSolver::PoissonSolver(PoissonSolver&&) noexcept = default;
PoissonSolver& PoissonSolver::operator=(PoissonSolver&&) noexcept = default;

SolveReport PoissonSolver::solve(std::span<const float> f, std::span<float> u,
                                 const Progress& progress) const
{
    return m_impl->solve(f, u, progress);
}

SolveReport PoissonSolver::solve(const std::vector<float>& f, std::vector<float>& u,
                                 const Progress& progress) const
{
    u.assign(f.size(), 0.0f);
    return m_impl->solve(std::span<const float>(f), std::span<float>(u), progress);
}

SolveReport PoissonSolver::solve(const std::vector<double>& f, std::vector<double>& u,
                                 const Progress& progress) const
{
    u.assign(f.size(), 0.0);
    return m_impl->solve(std::span<const double>(f), std::span<double>(u), progress);
}

int PoissonSolver::rows() const noexcept
{
    return m_impl->grid.rows;
}
int PoissonSolver::cols() const noexcept
{
    return m_impl->grid.cols;
}
std::size_t PoissonSolver::unknowns() const noexcept
{
    return m_impl->unknowns;
}

} // namespace basso::relief
