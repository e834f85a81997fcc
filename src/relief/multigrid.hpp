#pragma once
// Internal: the symmetric multigrid V-cycle that preconditions PoissonSolver's CG.
//
// Every level stores its grid with a zero border (one cell at the top/left,
// two at the bottom/right so that 2x2 aggregation and the 4x4 restriction
// stencil never need bounds checks). `diag` is the stencil diagonal of the
// operator A = -Δ: 4 for a Dirichlet unknown, the in-image neighbour count for
// the Neumann problem, 0 for "not an unknown" (background, border).
#include "row_spans.hpp"
#include <cstddef>
#include <cstdint>

#include <span>
#include <vector>

namespace basso::relief::detail {

struct Grid {
    int rows = 0, cols = 0; // interior size
    int stride = 0;         // cols + 3
    std::size_t size() const { return static_cast<std::size_t>(rows + 3) * stride; }
    std::size_t at(int r, int c) const
    {
        return static_cast<std::size_t>(r + 1) * stride + static_cast<std::size_t>(c + 1);
    }
};

/// One multigrid level: its grid, stencil diagonal, the row spans of its
/// unknowns, and work arrays (solution, right-hand side, residual).
struct Level {
    Grid grid;
    std::vector<std::uint8_t> diag;
    RowSpans spans;
    std::vector<float> u, f, r;
};

/// Builds the padded diagonal of level 0 from a row-major unpadded mask.
std::vector<std::uint8_t> fine_diagonal(const Grid& grid, std::span<const std::uint8_t> mask,
                                        bool neumann);

class Multigrid {
public:
    Multigrid(const Grid& fine, std::vector<std::uint8_t> fine_diag, bool neumann,
              int smoothing_sweeps);

    /// The fine right-hand side r of apply(), padded like the fine grid; the
    /// caller fills it on the unknown spans (0 elsewhere, never written).
    std::vector<float>& rhs() { return m_levels.front().f; }
    /// One W-cycle from zero: returns z ~ A^-1 r (padded like the fine grid,
    /// valid until the next call). Symmetric positive definite as a linear map
    /// (Neumann: on the mean-free subspace; z has mean 0).
    const std::vector<float>& apply();

    int levels() const { return static_cast<int>(m_levels.size()); }
    const std::vector<std::uint8_t>& fine_diag() const { return m_levels.front().diag; }

    const RowSpans& fine_spans() const { return m_levels.front().spans; }

private:
    void cycle(std::size_t level, bool zero_start);
    std::vector<Level> m_levels;
    bool m_neumann = false;
    int m_sweeps = 1;
    int m_gamma = 2;
};

} // namespace basso::relief::detail
