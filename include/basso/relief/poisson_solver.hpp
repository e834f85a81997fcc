#pragma once
/// PoissonSolver: the 5-point Poisson equation on an arbitrary pixel mask.
///
/// Unknowns are the foreground pixels of a rows x cols mask (row-major, 1 =
/// foreground). solve() finds u with
///     Δu(p) = u(E) + u(W) + u(N) + u(S) - 4 u(p) = f(p)   on every foreground p,
///     u = 0 on background pixels and outside the image        (Dirichlet).
/// If the mask has no background pixel at all the problem is solved with
/// Neumann boundaries at the image border instead (a neighbour outside the image
/// is left out of the stencil); f is then made compatible by subtracting its
/// mean and the solution is returned with mean 0.
///
/// Method: conjugate gradients in double precision, preconditioned by one
/// symmetric geometric-multigrid W-cycle in float: cell-centred 2x2 coarsening
/// (a coarse cell is an unknown when all four children are), red-black
/// Gauss-Seidel (red-black before, black-red after the coarse correction),
/// bilinear prolongation and its exact transpose as restriction (constant
/// extension at the image border in the Neumann case), rediscretised 5-point
/// coarse operators. The iteration count does not grow with the grid size:
/// 8-11 CG iterations for a relative residual of 1e-6 from 64^2 to 4096^2 on
/// disks, holey/irregular masks and random masks. Matrix-free; about 50 bytes
/// per pixel while solving; every kernel runs only over the per-row spans of
/// the unknowns (the background columns left and right of the model are
/// skipped); both cores via OpenMP with work-balanced row blocks (levels with
/// under 65536 span cells run serially, outside any OpenMP construct).
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "basso/core/progress.hpp"

namespace basso::relief {

struct SolverOptions {
    /// Stop when ||f - Δu|| <= tolerance * ||f|| (2-norms over foreground).
    double tolerance = 1e-6;
    /// NumericalError when not converged after this many CG iterations.
    int max_iterations = 200;
    /// Gauss-Seidel sweeps before and after the coarse correction per level.
    int smoothing_sweeps = 1;
};

struct SolveReport {
    int iterations = 0;             ///< CG iterations done
    double relative_residual = 0.0; ///< ||f - Δu|| / ||f||, recomputed at the end
    int levels = 0;                 ///< multigrid levels used
    bool neumann = false;           ///< true if the mask had no background
};

class PoissonSolver {
public:
    /// mask: rows * cols entries, row-major, non-zero = foreground (unknown).
    /// Builds the multigrid hierarchy. Throws InputError("poisson solver", ...)
    /// if the sizes do not match or rows, cols < 1.
    PoissonSolver(const std::vector<std::uint8_t>& mask, int rows, int cols,
                  SolverOptions options = {});
    ~PoissonSolver();
    PoissonSolver(PoissonSolver&&) noexcept;
    PoissonSolver& operator=(PoissonSolver&&) noexcept;

    /// Solves Δu = f (see above). Not thread-safe: the hierarchy holds the
    /// multigrid work arrays. f, u: rows * cols entries, row-major; f is
    /// read only on foreground pixels; u is resized and gets 0 on background.
    /// A zero f (after the Neumann mean removal) gives u = 0 at once.
    /// Throws NumericalError if f holds a non-finite value on the foreground or
    /// CG breaks down / does not reach the tolerance in max_iterations;
    /// InputError("poisson solver", ...) if f has the wrong size.
    SolveReport solve(const std::vector<float>& f, std::vector<float>& u,
                      const Progress& progress = {}) const;
    /// The same on caller-owned storage; u must already have rows * cols entries.
    SolveReport solve(std::span<const float> f, std::span<float> u,
                      const Progress& progress = {}) const;
    SolveReport solve(const std::vector<double>& f, std::vector<double>& u,
                      const Progress& progress = {}) const;

    int rows() const noexcept;
    int cols() const noexcept;
    std::size_t unknowns() const noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace basso::relief
