#include "basso/core/error.hpp"
#include "basso/relief/poisson_solver.hpp"
#include "kernel_paths.hpp"
#include "relief_fixtures.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using basso::relief::PoissonSolver;
using basso::relief::SolveReport;
using Mask = std::vector<std::uint8_t>;

namespace {

// Δu with u = 0 off the mask (Dirichlet) or, for a full mask, Neumann at the border.
std::vector<double> laplacian(const Mask& m, int R, int C, const std::vector<double>& u)
{
    const bool neumann = std::all_of(m.begin(), m.end(), [](auto v) { return v != 0; });
    std::vector<double> out(u.size(), 0.0);
    for (int r = 0; r < R; ++r)
        for (int c = 0; c < C; ++c) {
            const std::size_t k = std::size_t(r) * C + c;
            if (!m[k])
                continue;
            const int dr[4] = {0, 0, 1, -1}, dc[4] = {1, -1, 0, 0};
            double s = 0.0;
            for (int i = 0; i < 4; ++i) {
                const int rr = r + dr[i], cc = c + dc[i];
                const bool inside = rr >= 0 && rr < R && cc >= 0 && cc < C;
                if (!inside && neumann)
                    continue;
                s -= u[k];
                if (inside && m[std::size_t(rr) * C + cc])
                    s += u[std::size_t(rr) * C + cc];
            }
            out[k] = s;
        }
    return out;
}

double relative_residual(const Mask& m, int R, int C, const std::vector<double>& f,
                         const std::vector<double>& u)
{
    const auto lu = laplacian(m, R, C, u);
    double num = 0, den = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
        if (m[k])
            num += (f[k] - lu[k]) * (f[k] - lu[k]), den += f[k] * f[k];
    return std::sqrt(num / den);
}

// The same system assembled for Eigen and solved directly.
std::vector<double> eigen_solve(const Mask& m, int R, int C, const std::vector<double>& f)
{
    std::vector<int> id(m.size(), -1);
    int n = 0;
    for (std::size_t k = 0; k < m.size(); ++k)
        if (m[k])
            id[k] = n++;
    std::vector<Eigen::Triplet<double>> t;
    Eigen::VectorXd b(n);
    for (int r = 0; r < R; ++r)
        for (int c = 0; c < C; ++c) {
            const std::size_t k = std::size_t(r) * C + c;
            if (!m[k])
                continue;
            t.emplace_back(id[k], id[k], 4.0);
            b[id[k]] = -f[k];
            const int dr[4] = {0, 0, 1, -1}, dc[4] = {1, -1, 0, 0};
            for (int i = 0; i < 4; ++i) {
                const int rr = r + dr[i], cc = c + dc[i];
                if (rr >= 0 && rr < R && cc >= 0 && cc < C && m[std::size_t(rr) * C + cc])
                    t.emplace_back(id[k], id[std::size_t(rr) * C + cc], -1.0);
            }
        }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    REQUIRE(ldlt.info() == Eigen::Success);
    const Eigen::VectorXd x = ldlt.solve(b);
    std::vector<double> u(m.size(), 0.0);
    for (std::size_t k = 0; k < m.size(); ++k)
        if (m[k])
            u[k] = x[id[k]];
    return u;
}

std::vector<double> random_rhs(std::size_t n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    std::vector<double> f(n);
    for (auto& v : f)
        v = d(rng);
    return f;
}

// A disk of radius 0.45 of the side with two holes and a one-pixel spur.
Mask irregular_mask(int n)
{
    Mask m(std::size_t(n) * n, 0);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = (c + 0.5) / n - 0.5, y = (r + 0.5) / n - 0.5;
            const bool disk = x * x + y * y < 0.2;
            const bool hole = std::hypot(x - 0.15, y) < 0.08 || std::hypot(x + 0.1, y + 0.2) < 0.05;
            const bool wave = std::fabs(std::sin(12 * x) * std::cos(9 * y)) < 0.85;
            m[std::size_t(r) * n + c] = (disk && !hole && wave) || (r == n / 2 && c < n / 2);
        }
    return m;
}

} // namespace

TEST_CASE("solver: analytic solution on a disk", "[relief][solver]")
{
    // u = (R^2 - x^2 - y^2) / 4 has Δ5 u = -1 exactly; only the staircase
    // boundary (within one pixel of the circle) differs from the analytic one.
    const int n = 201;
    const double radius = 90.0;
    Mask m(n * n);
    std::vector<double> f(n * n, 0.0), exact(n * n, 0.0);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = c - 100.0, y = r - 100.0, rr = x * x + y * y;
            const std::size_t k = std::size_t(r) * n + c;
            m[k] = rr < radius * radius;
            f[k] = m[k] ? -1.0 : 0.0;
            exact[k] = m[k] ? (radius * radius - rr) / 4 : 0.0;
        }
    const PoissonSolver solver(m, n, n);
    std::vector<double> u;
    const SolveReport rep = solver.solve(f, u);
    CHECK(rep.relative_residual <= 1e-6);
    CHECK(relative_residual(m, n, n, f, u) <= 1.1e-6);
    double worst = 0;
    for (std::size_t k = 0; k < u.size(); ++k)
        worst = std::max(worst, std::fabs(u[k] - exact[k]));
    CHECK(worst / (radius * radius / 4) < 0.02);
    CHECK(u[100 * n + 100] == Approx(radius * radius / 4).epsilon(0.02));
}

TEST_CASE("solver: manufactured solution on an irregular mask", "[relief][solver]")
{
    const int n = 160;
    const Mask m = irregular_mask(n);
    std::vector<double> exact(m.size(), 0.0);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            if (m[std::size_t(r) * n + c])
                exact[std::size_t(r) * n + c] = std::sin(0.05 * r) * std::cos(0.07 * c) + 2;
    const auto f = laplacian(m, n, n, exact);
    const PoissonSolver solver(m, n, n);
    std::vector<double> u;
    const SolveReport rep = solver.solve(f, u);
    CHECK(rep.relative_residual <= 1e-6);
    double worst = 0;
    for (std::size_t k = 0; k < u.size(); ++k)
        worst = std::max(worst, std::fabs(u[k] - exact[k]));
    CHECK(worst < 1e-3);
    for (std::size_t k = 0; k < u.size(); ++k)
        if (!m[k])
            REQUIRE(u[k] == 0.0);
}

TEST_CASE("solver: iteration count is flat from 64^2 to 1024^2", "[relief][solver]")
{
    std::vector<int> iterations;
    for (int n : {64, 128, 256, 512, 1024}) {
        const Mask m = irregular_mask(n);
        const auto f = random_rhs(m.size(), 1);
        const PoissonSolver solver(m, n, n);
        std::vector<double> u;
        const SolveReport rep = solver.solve(f, u);
        INFO("n = " << n << ": " << rep.iterations << " iterations");
        CHECK(rep.relative_residual <= 1e-6);
        iterations.push_back(rep.iterations);
    }
    const auto [lo, hi] = std::minmax_element(iterations.begin(), iterations.end());
    INFO("iterations " << iterations[0] << " .. " << iterations.back());
    CHECK(*hi <= 20);
    CHECK(*hi - *lo <= 4);
}

namespace {

void check_against_eigen()
{
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const int R = 17 + 5 * int(seed), C = 40 - 3 * int(seed);
        const double density = 0.5 + 0.08 * seed; // around the percolation threshold
        const Mask m = basso::test::relief::random_mask(R, C, density, seed);
        const auto f = random_rhs(m.size(), 100 + seed);
        const auto ref = eigen_solve(m, R, C, f);
        // A residual of 1e-6 bounds the error only up to the condition number;
        // ask for more so that the solutions themselves agree to 1e-6.
        basso::relief::SolverOptions options;
        options.tolerance = 1e-9;
        const PoissonSolver solver(m, R, C, options);
        std::vector<double> u;
        const SolveReport rep = solver.solve(f, u);
        double num = 0, den = 0;
        for (std::size_t k = 0; k < u.size(); ++k)
            num += (u[k] - ref[k]) * (u[k] - ref[k]), den += ref[k] * ref[k];
        INFO("seed " << seed << " iterations " << rep.iterations);
        CHECK(std::sqrt(num / den) < 1e-6);
        CHECK(relative_residual(m, R, C, f, u) <= 1e-8);
    }
}

} // namespace

// The smoother's row kernel is dispatched at run time: the baseline is forced
// in one case, AVX2 + FMA (skipped with a warning where the CPU lacks it) in
// the other.
TEST_CASE("solver: agrees with Eigen's SimplicialLDLT on random masks (baseline)",
          "[relief][solver]")
{
    CHECK(basso::test::relief::on_baseline(check_against_eigen).relax_baseline);
}

TEST_CASE("solver: agrees with Eigen's SimplicialLDLT on random masks (AVX2 + FMA)",
          "[relief][solver][avx2]")
{
    if (const auto runs = basso::test::relief::on_avx2_fma(check_against_eigen))
        CHECK(runs->relax_avx2);
}

TEST_CASE("solver: single pixels, border pixels and separate regions", "[relief][solver]")
{
    const int R = 7, C = 9;
    Mask m(R * C, 0);
    m[0] = 1;                   // corner pixel, alone
    m[3 * C + 4] = 1;           // isolated interior pixel
    for (int c = 0; c < C; ++c) // a one-pixel-wide line along the bottom border
        m[(R - 1) * C + c] = 1;
    std::vector<double> f(R * C, 0.0);
    for (std::size_t k = 0; k < f.size(); ++k)
        f[k] = m[k] ? -4.0 : 0.0;
    const PoissonSolver solver(m, R, C);
    std::vector<double> u;
    solver.solve(f, u);
    CHECK(u[0] == Approx(1.0)); // 4u = 4
    CHECK(u[3 * C + 4] == Approx(1.0));
    const auto ref = eigen_solve(m, R, C, f);
    for (std::size_t k = 0; k < u.size(); ++k)
        REQUIRE(u[k] == Approx(ref[k]).margin(1e-6));
}

TEST_CASE("solver: Neumann problem when there is no background", "[relief][solver]")
{
    const int R = 70, C = 90;
    const Mask m(R * C, 1);
    auto f = random_rhs(m.size(), 5);
    const PoissonSolver solver(m, R, C);
    std::vector<double> u;
    const SolveReport rep = solver.solve(f, u);
    CHECK(rep.neumann);
    double mean_f = 0, mean_u = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
        mean_f += f[k] / static_cast<double>(f.size()),
            mean_u += u[k] / static_cast<double>(u.size());
    CHECK(std::fabs(mean_u) < 1e-9);
    for (auto& v : f)
        v -= mean_f; // the compatible part is what was solved
    CHECK(relative_residual(m, R, C, f, u) <= 1.1e-6);
}

TEST_CASE("solver: float interface, zero rhs and errors", "[relief][solver]")
{
    const int n = 32;
    const Mask m = irregular_mask(n);
    const PoissonSolver solver(m, n, n);
    std::vector<float> u(3, 1.0f);
    const SolveReport rep = solver.solve(std::vector<float>(m.size(), 0.0f), u);
    CHECK(rep.iterations == 0);
    CHECK(u.size() == m.size());
    CHECK(std::all_of(u.begin(), u.end(), [](float v) { return v == 0.0f; }));

    std::vector<float> f(m.size(), 1.0f);
    f[std::find(m.begin(), m.end(), 1) - m.begin()] = std::numeric_limits<float>::quiet_NaN();
    CHECK_THROWS_AS(solver.solve(f, u), basso::NumericalError);
    CHECK_THROWS_AS(solver.solve(std::vector<float>(5, 1.0f), u), basso::InputError);
    CHECK_THROWS_AS(PoissonSolver(Mask(10, 1), 3, 3), basso::InputError);
}
