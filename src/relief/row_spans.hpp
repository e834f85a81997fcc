#pragma once
// Internal: per-row column spans of the unknowns of a padded grid, and the
// row-block loops that the solver and the multigrid kernels run on them.
//
// Only the columns [lo[r], hi[r]) of row r hold unknowns; every array the
// solver keeps is 0 outside them and no kernel ever writes a non-zero there,
// so the kernels skip the background (about half of a typical depth map).
// Row blocks are balanced by span width, not by row count, so that both
// threads get the same work on a model that fills one half of the image.
#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <omp.h>

namespace basso::relief::detail {

struct RowSpans {
    std::vector<int> lo, hi; // per interior row; lo == hi for a row without unknowns
    std::vector<long> work;  // work[r] = cost of rows < r (size rows + 1)
    bool parallel = false;   // big enough to be worth a parallel region

    int rows() const { return static_cast<int>(lo.size()); }
    /// Rows [first, last) of block t of n, balanced by work.
    void block(int t, int n, int& first, int& last) const
    {
        const long total = work.back();
        const auto find = [&](int i) {
            const long target = total * i / n;
            return static_cast<int>(std::lower_bound(work.begin(), work.end(), target) -
                                    work.begin());
        };
        first = t == 0 ? 0 : find(t);
        last = t + 1 == n ? rows() : find(t + 1);
    }
};

/// Spans of the cells with diag != 0 of a padded grid (stride, rows).
/// `parallel_min_cells`: fewer unknown-span cells run serially.
inline RowSpans make_spans(const std::uint8_t* diag, int rows, int cols, int stride,
                           long parallel_min_cells)
{
    RowSpans s;
    s.lo.assign(static_cast<std::size_t>(rows), 0);
    s.hi.assign(static_cast<std::size_t>(rows), 0);
    s.work.assign(static_cast<std::size_t>(rows) + 1, 0);
    for (int r = 0; r < rows; ++r) {
        const std::uint8_t* d = diag + static_cast<std::size_t>(r + 1) * stride + 1;
        int lo = 0, hi = cols;
        while (lo < cols && !d[lo])
            ++lo;
        while (hi > lo && !d[hi - 1])
            --hi;
        if (lo == cols)
            lo = hi = 0;
        s.lo[static_cast<std::size_t>(r)] = lo, s.hi[static_cast<std::size_t>(r)] = hi;
        // A row costs its span plus a fixed overhead (loop set-up, row buffers).
        s.work[static_cast<std::size_t>(r) + 1] =
            s.work[static_cast<std::size_t>(r)] + (hi - lo) + 16;
    }
    s.parallel = s.work.back() >= parallel_min_cells;
    return s;
}

/// Row blocks per parallel region: a fixed number, several per thread, that
/// the threads take one at a time. On a machine busy with other work a thread
/// may wait for a core for a whole time slice; with one block per thread the
/// region then waits for it, and two threads ran the solve slower than one
/// (measured: 1600 x 1600 beside two busy processes, 0.88 s against 0.68 s on
/// one thread). With small blocks the thread that has a core takes the work
/// of the one that has not. Fixed, not per thread, so that sums add the same
/// partials in the same order whatever the thread count.
inline constexpr int region_blocks = 32;

/// Runs body(first_row, last_row) on work-balanced row blocks, taken by the
/// threads as they come, when the spans are big; else one block on the
/// calling thread without entering OpenMP at all. (An `omp parallel if
/// (false)` still builds a team and makes a futex call at its end; the
/// W-cycle visits the small levels tens of thousands of times per solve, so
/// that alone cost a sixth of the solve.)
template <class Body> void row_blocks(const RowSpans& s, Body&& body)
{
    if (!s.parallel) {
        body(0, s.rows());
        return;
    }
    std::atomic<int> next{0};
#pragma omp parallel
    {
        for (int b = next++; b < region_blocks; b = next++) {
            int first = 0, last = 0;
            s.block(b, region_blocks, first, last);
            body(first, last);
        }
    }
}

/// Like row_blocks, for a body returning a partial sum: returns the sum of the
/// partials, added in block order (the same for every thread count).
template <class Body> double row_blocks_sum(const RowSpans& s, Body&& body)
{
    if (!s.parallel)
        return body(0, s.rows());
    std::array<double, region_blocks> part{};
    std::atomic<int> next{0};
#pragma omp parallel
    {
        for (int b = next++; b < region_blocks; b = next++) {
            int first = 0, last = 0;
            s.block(b, region_blocks, first, last);
            part[static_cast<std::size_t>(b)] = body(first, last);
        }
    }
    double sum = 0.0;
    for (double p : part)
        sum += p;
    return sum;
}

} // namespace basso::relief::detail
