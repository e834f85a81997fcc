#include "dilate.hpp"

#include "envelope.hpp"

#include "basso/core/error.hpp"
#include "basso/core/simd_clones.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace basso::morph::detail {

namespace {

/// The row kernels for |dy| = 0 .. reach, their symmetric tables one after
/// the other in `storage`.
std::vector<RowKernel> make_kernels(const Footprint& footprint, std::vector<float>& storage)
{
    const bool arc = footprint.cutter().shape() == tool::Shape::ball;
    const double r_px = footprint.radius_px();
    std::vector<RowKernel> kernels(static_cast<std::size_t>(footprint.reach() + 1));
    std::size_t total = 0;
    for (int dy = 0; dy <= footprint.reach(); ++dy)
        total += static_cast<std::size_t>(2 * footprint.half_width(dy) + 1);
    storage.assign(total, 0.0f);
    std::size_t at = 0;
    for (int dy = 0; dy <= footprint.reach(); ++dy) {
        const std::vector<float>& half = footprint.row_profile(dy);
        const int w = footprint.half_width(dy);
        float* table = storage.data() + at;
        at += static_cast<std::size_t>(2 * w + 1);
        for (int k = -w; k <= w; ++k)
            table[k + w] = half[k < 0 ? -k : k];
        RowKernel& kernel = kernels[dy];
        kernel.g = table + w;
        kernel.w = w;
        kernel.arc = arc;
        kernel.rho2 = static_cast<float>(r_px * r_px - double(dy) * dy);
        kernel.inv_pixel = static_cast<float>(1.0 / footprint.pixel());
        kernel.table = storage.data();
    }
    return kernels;
}

struct Plan {
    const float* src;
    int rows, cols, offset;
    float* out;
    int* arg;
    int out_cols;
    const RowIntervals* wanted;
};

/// The union of two sorted interval lists.
void merge_intervals(const std::vector<std::pair<int, int>>& a,
                     const std::vector<std::pair<int, int>>& b,
                     std::vector<std::pair<int, int>>& out)
{
    out.clear();
    std::size_t i = 0, j = 0;
    while (i < a.size() || j < b.size()) {
        const bool take_a = j == b.size() || (i < a.size() && a[i].first <= b[j].first);
        const std::pair<int, int> next = take_a ? a[i++] : b[j++];
        if (!out.empty() && next.first <= out.back().second)
            out.back().second = std::max(out.back().second, next.second);
        else
            out.push_back(next);
    }
}

/// The union of the wanted ranges of output rows [y_begin, y_end).
void wanted_union(const RowIntervals& wanted, int y_begin, int y_end,
                  std::vector<std::pair<int, int>>& out, std::vector<std::pair<int, int>>& scratch)
{
    out.clear();
    for (int y = y_begin; y < y_end; ++y) {
        merge_intervals(out, wanted[y], scratch);
        out.swap(scratch);
    }
}

/// Lower bounds for pruning: per output row and chunk of prune_block
/// columns, the least value the row holds in the chunk (+inf for a chunk
/// off the grid: nothing there to raise). Chunk c covers the cells that
/// sources (c - pad) * prune_block .. + prune_block - 1 sit on, so source
/// block b sits on chunk b + pad. The rows only rise, so a bound taken
/// early stays valid.
void chunk_minima(const Plan& plan, int y0, int y_begin, int y_end, int pad, int chunks,
                  std::vector<float>& bounds)
{
    constexpr float none = std::numeric_limits<float>::infinity();
    for (int y = y_begin; y < y_end; ++y) {
        const float* row = plan.out + static_cast<std::size_t>(y) * plan.out_cols;
        float* out = bounds.data() + static_cast<std::size_t>(y - y0) * chunks;
        for (int c = 0; c < chunks; ++c) {
            const int x0 = (c - pad) * prune_block + plan.offset;
            const int x_begin = std::max(0, x0);
            const int x_end = std::min(plan.out_cols, x0 + prune_block);
            float least = none;
            for (int x = x_begin; x < x_end; ++x)
                least = std::min(least, row[x]);
            out[c] = least;
        }
    }
}

/// skip[b] = 1 when no source of block b can raise the row: for every chunk
/// k chunks away, maxima[b] - t_k <= bound of that chunk, t_k the least the
/// profile gives up over the distance from the block to the chunk (the
/// profile grows with distance). The test is the float expression a source
/// would be compared by, so a skipped source could not have won. live[c]
/// (c from -reach_chunks, as bounds; zero on entry) = 1 where some block
/// fails the test.
BASSO_SIMD_CLONES void skip_blocks(const float* maxima, int blocks, const float* bounds,
                                   const float* lift, int reach_chunks, std::uint8_t* skip,
                                   std::uint8_t* live)
{
    for (int b = 0; b < blocks; ++b)
        skip[b] = 1;
    for (int k = -reach_chunks; k <= reach_chunks; ++k) {
        const float t = lift[k < 0 ? -k : k];
        const float* m = bounds + k;
        std::uint8_t* l = live + k;
        for (int b = 0; b < blocks; ++b) {
            const std::uint8_t below = maxima[b] - t <= m[b] ? 1 : 0;
            skip[b] &= below;
            l[b] |= below ^ 1;
        }
    }
}

/// Per block of source row f: its highest material value (-inf if none).
void block_maxima(const float* f, int cols, std::vector<float>& maxima)
{
    maxima.assign(maxima.size(), -std::numeric_limits<float>::infinity());
    for (int c = 0; c < cols; ++c)
        if (f[c] > maxima[c / prune_block])
            maxima[c / prune_block] = f[c];
}

/// Row offsets seeded early: every seed_step-th one, so that each output row
/// holds close to its final value before most offsets run (the best offset
/// is within seed_step / 2 rows of one of them), which makes the pruning
/// tests of the remaining offsets tight.
constexpr int seed_step = 16;

class BlockDilation {
public:
    static constexpr int refresh_rows = 8;

    BlockDilation(const Plan& plan, const std::vector<RowKernel>& kernels, int y0, int y1)
        : m_plan(plan), m_kernels(kernels), m_y0(y0), m_y1(y1),
          m_reach(static_cast<int>(kernels.size()) - 1),
          m_blocks((plan.cols + prune_block - 1) / prune_block), m_pad(m_reach / prune_block + 2),
          m_chunks(m_blocks + 2 * m_pad), m_maxima(m_blocks)
    {
        for (int dy = 1; dy <= m_reach; ++dy)
            (dy % seed_step == 0 ? m_seeds : m_others).push_back(dy);
    }

    /// Row offset 0 first, unpruned: it gives every output row a lower bound.
    /// Then the seed offsets and the others, each source block skipped for
    /// an offset when it cannot raise the rows it reaches above what they
    /// already hold.
    void run(RowEnvelopes& envelopes)
    {
        const std::vector<int> zero{0};
        for (int r = std::max(0, m_y0 - m_plan.offset);
             r < std::min(m_plan.rows, m_y1 - m_plan.offset); ++r)
            process_row(r, zero, false, envelopes);
        m_bounds.resize(static_cast<std::size_t>(m_y1 - m_y0) * m_chunks);
        for (const std::vector<int>* offsets : {&m_seeds, &m_others}) {
            if (offsets->empty())
                continue;
            chunk_minima(m_plan, m_y0, m_y0, m_y1, m_pad, m_chunks, m_bounds);
            const int dy_max = offsets->back();
            const int r_begin = std::max(0, m_y0 - dy_max - m_plan.offset);
            const int r_end = std::min(m_plan.rows, m_y1 + dy_max - m_plan.offset);
            for (int r = r_begin; r < r_end; ++r) {
                // The rows the next sources reach have risen meanwhile: tighter bounds.
                if (r > r_begin && (r - r_begin) % refresh_rows == 0) {
                    const int y = r + m_plan.offset;
                    chunk_minima(m_plan, m_y0, std::max(m_y0, y - dy_max),
                                 std::min(m_y1, y + dy_max + refresh_rows), m_pad, m_chunks,
                                 m_bounds);
                }
                process_row(r, *offsets, true, envelopes);
            }
        }
    }

private:
    RowTarget target(int y) const
    {
        const std::size_t at = static_cast<std::size_t>(y) * m_plan.out_cols;
        return RowTarget{m_plan.out + at, m_plan.arg ? m_plan.arg + at : nullptr};
    }
    bool inside(int y) const { return y >= m_y0 && y < m_y1; }
    /// Skip flags and live chunks of a lane (stored after those of the
    /// lanes already in m_lanes).
    void set_skips(int dy, int y_first, int y_second, Lane& lane);
    /// Source row r under the given row offsets (ascending).
    void process_row(int r, const std::vector<int>& offsets, bool prune, RowEnvelopes& envelopes);

    const Plan& m_plan;
    const std::vector<RowKernel>& m_kernels;
    int m_y0, m_y1, m_reach, m_blocks, m_pad, m_chunks;
    std::vector<int> m_seeds, m_others;
    std::vector<float> m_bounds;
    std::vector<float> m_pair; // bounds of a lane's two rows, the lower
    std::vector<float> m_lift;
    std::vector<float> m_maxima;
    std::vector<std::uint8_t> m_skips, m_live;
    std::vector<Lane> m_lanes;
    std::vector<std::pair<int, int>> m_ranges, m_scratch;
};

void BlockDilation::set_skips(int dy, int y_first, int y_second, Lane& lane)
{
    const RowKernel& kernel = m_kernels[dy];
    // The chunk k >= 1 blocks away is at least (k - 1) * prune_block + 1
    // cells from every source of the block; chunks farther than w are out of reach.
    const int reach_chunks = kernel.w >= 1 ? (kernel.w - 1) / prune_block + 1 : 0;
    m_lift.resize(static_cast<std::size_t>(reach_chunks) + 1);
    m_lift[0] = kernel.g[0];
    for (int k = 1; k <= reach_chunks; ++k)
        m_lift[k] = kernel.g[(k - 1) * prune_block + 1];
    const float* first = m_bounds.data() + static_cast<std::size_t>(y_first - m_y0) * m_chunks;
    const float* bounds = first;
    if (y_second >= 0) {
        const float* second =
            m_bounds.data() + static_cast<std::size_t>(y_second - m_y0) * m_chunks;
        m_pair.resize(static_cast<std::size_t>(m_chunks));
        for (int c = 0; c < m_chunks; ++c)
            m_pair[c] = std::min(first[c], second[c]);
        bounds = m_pair.data();
    }
    std::uint8_t* skip = m_skips.data() + static_cast<std::size_t>(m_lanes.size()) * m_blocks;
    std::uint8_t* live = m_live.data() + static_cast<std::size_t>(m_lanes.size()) * m_chunks;
    std::fill(live, live + m_chunks, std::uint8_t{0});
    skip_blocks(m_maxima.data(), m_blocks, bounds + m_pad, m_lift.data(), reach_chunks, skip,
                live + m_pad);
    lane.skip = skip;
    lane.live = live;
    lane.live_origin = m_plan.offset - m_pad * prune_block;
    lane.live_chunks = m_chunks;
}

void BlockDilation::process_row(int r, const std::vector<int>& offsets, bool prune,
                                RowEnvelopes& envelopes)
{
    const float* f = m_plan.src + static_cast<std::size_t>(r) * m_plan.cols;
    const int y = r + m_plan.offset;
    if (prune)
        block_maxima(f, m_plan.cols, m_maxima);
    m_lanes.clear();
    m_skips.resize(offsets.size() * static_cast<std::size_t>(m_blocks));
    m_live.resize(offsets.size() * static_cast<std::size_t>(m_chunks));
    // Each (row, |dy|) envelope is built once and written to both rows it
    // serves when they lie in the block.
    for (const int dy : offsets) {
        const bool above = inside(y - dy);
        const bool below = dy > 0 && inside(y + dy);
        if (!above && !below)
            continue;
        const int y_first = above ? y - dy : y + dy;
        Lane lane{&m_kernels[dy], target(y_first), above && below ? target(y + dy) : RowTarget{}};
        if (prune)
            set_skips(dy, y_first, above && below ? y + dy : -1, lane);
        m_lanes.push_back(lane);
    }
    if (m_lanes.empty())
        return;
    m_ranges.assign(1, {0, m_plan.out_cols});
    const int dy_max = offsets.back();
    if (m_plan.wanted)
        wanted_union(*m_plan.wanted, std::max(m_y0, y - dy_max), std::min(m_y1, y + dy_max + 1),
                     m_ranges, m_scratch);
    for (const auto& [x_begin, x_end] : m_ranges)
        envelopes.accumulate(f, m_plan.cols, m_plan.offset, m_lanes, x_begin, x_end,
                             r * m_plan.cols);
}

} // namespace

RowIntervals intervals_of(const std::vector<std::uint8_t>& wanted, int rows, int cols,
                          int merge_gap)
{
    RowIntervals intervals(static_cast<std::size_t>(rows));
#pragma omp parallel for schedule(static)
    for (int y = 0; y < rows; ++y) {
        const std::uint8_t* row = wanted.data() + static_cast<std::size_t>(y) * cols;
        auto& list = intervals[y];
        for (int x = 0; x < cols; ++x) {
            if (!row[x])
                continue;
            if (!list.empty() && x - list.back().second < merge_gap)
                list.back().second = x + 1;
            else
                list.emplace_back(x, x + 1);
        }
    }
    return intervals;
}

void dilate(const float* src, int rows, int cols, int offset, const Footprint& footprint,
            float* out, int* arg, int out_rows, int out_cols, const RowIntervals* wanted)
{
    std::vector<float> tables;
    const std::vector<RowKernel> kernels = make_kernels(footprint, tables);
    const Plan plan{src, rows, cols, offset, out, arg, out_cols, wanted};
    // Contiguous blocks, one per thread: the work per row is uniform, and
    // big blocks keep the +dy / -dy sharing of envelopes.
    const int blocks = std::clamp(omp_get_max_threads(), 1, std::max(1, out_rows));
#pragma omp parallel
    {
        RowEnvelopes envelopes;
#pragma omp for schedule(static, 1)
        for (int b = 0; b < blocks; ++b) {
            const int y0 = static_cast<int>(static_cast<long long>(out_rows) * b / blocks);
            const int y1 = static_cast<int>(static_cast<long long>(out_rows) * (b + 1) / blocks);
            BlockDilation(plan, kernels, y0, y1).run(envelopes);
        }
    }
}

const float* material_heights(const HeightField& field, const char* source,
                              std::vector<float>& storage)
{
    if (field.empty())
        throw InputError(source, "the height field is empty");
    const std::vector<float>& heights = field.heights();
    bool all_finite = true;
    for (const float h : heights)
        all_finite = all_finite && std::isfinite(h);
    if (all_finite)
        return heights.data();
    storage = material_heights(field, source);
    return storage.data();
}

std::vector<float> material_heights(const HeightField& field, const char* source)
{
    if (field.empty())
        throw InputError(source, "the height field is empty");
    std::vector<float> heights = field.heights();
    for (std::size_t i = 0; i < heights.size(); ++i) {
        if (std::isfinite(heights[i]))
            continue;
        if (field.mask()[i])
            throw InputError(source, "height of cell (" + std::to_string(i / field.cols()) + ", " +
                                         std::to_string(i % field.cols()) + ") is not finite");
        heights[i] = 0.0f;
    }
    return heights;
}

} // namespace basso::morph::detail
