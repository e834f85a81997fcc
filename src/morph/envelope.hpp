#pragma once
// Internal: the 1D max-plus transform with a convex kernel, the building
// block of the CL surface and the opening.
//
//   out[x] = max(out[x], max_{j : |x - (j + shift)| <= w} f[j] - g[|x - (j + shift)|])
//
// for x in [0, out_n). g[0..w] is a convex, non-decreasing row profile, so
// the difference of two shifted copies is monotone and the source that wins
// moves right with x: the upper envelope is built with a stack in the manner
// of Felzenszwalb & Huttenlocher's distance transform, O(n) pushes and pops
// plus one crossing search per source. Sources that are -inf or NaN hold no
// material and are skipped. Kernels up to direct_max_w() cells wide skip the
// stack and are computed directly (direct.hpp), which is faster there.
#include <cstdint>
#include <vector>

namespace basso::morph::detail {

struct RowKernel {
    const float* g = nullptr; // g[-w..w] (symmetric, g[-k] = g[k]), mm
    int w = 0;                // half-width in cells
    // A ball's row profile is a circular arc of radius rho (cells) once heights
    // are divided by the pixel size; two arcs then cross at a closed-form
    // point, which replaces the binary search by a guess and a check.
    bool arc = false;
    float rho2 = 0.0f;      // rho^2 in cells^2
    float inv_pixel = 1.0f; // 1 / pixel (1/mm)
    // The table all kernels of a footprint share (g points into it; SIMD
    // builds gather from it by offset); null: g is on its own.
    const float* table = nullptr;
};

/// Where a row transform goes: values raised by max and, when `arg` is set,
/// the index of the source that raised each one.
struct RowTarget {
    float* value = nullptr;
    int* arg = nullptr;
    void update(int x, float v, int source) const
    {
        if (v > value[x]) {
            value[x] = v;
            if (arg)
                arg[x] = source;
        }
    }
};

/// Sources are pruned in blocks of this many columns (see Lane::skip).
constexpr int prune_block = 8;

/// Fewer kernels than this left over after whole SIMD groups of `group`
/// lanes: the scalar build (a SIMD group step costs about as much as this
/// many scalar chains: 6 of 16 lanes, 3 of 8).
constexpr int simd_min_lanes(int group)
{
    return group * 3 / 8;
}

/// One row transform to compute: a kernel and the rows it raises.
struct Lane {
    const RowKernel* kernel = nullptr;
    RowTarget first;
    RowTarget second; ///< value null: none
    /// Per block of prune_block sources (may be null): nonzero when no source
    /// of the block can raise the targets above what they already hold.
    const std::uint8_t* skip = nullptr;
    /// Per chunk of prune_block cells (may be null): nonzero where some
    /// source that was not skipped may raise a target; cells of the other
    /// chunks are left out of the write-out. Chunk c covers the cells from
    /// live_origin + c * prune_block on; there are live_chunks of them.
    const std::uint8_t* live = nullptr;
    int live_origin = 0;
    int live_chunks = 0;
};

/// Upper envelopes of one source row under several kernels at once. The
/// stack updates of one kernel form a chain of dependent steps (each needs
/// the previous crossing); interleaving the kernels lets the processor run
/// independent chains side by side.
class RowEnvelopes {
public:
    /// f: n source values (mm); shift: output index of f[0]. For x in
    /// [x_begin, x_end), raises each lane's targets to the transform of f by
    /// its kernel; source_base + j names source j in the targets' `arg`.
    /// Values are the float expressions f[j] - g[k] a brute-force loop
    /// compares; only where two sources tie to float rounding may the other
    /// one be taken (differences of ~1e-7 mm).
    void accumulate(const float* f, int n, int shift, const std::vector<Lane>& lanes, int x_begin,
                    int x_end, int source_base);

private:
    /// accumulate for lanes whose kernels are wider than direct_max_w.
    void envelopes(const float* f, int n, int shift, const std::vector<Lane>& lanes, int x_begin,
                   int x_end, int source_base);
    /// The envelope of each lane from first_lane on into m_source (sources
    /// left to right) and m_start (where each starts to win), m_count
    /// entries, lane a at a * m_capacity.
    template <bool arc>
    void build(const float* f, int shift, const std::vector<Lane>& lanes, int first_lane);
    /// Writes lane a's envelope to its targets on [x_begin, x_end).
    template <bool with_arg>
    void sweep(const float* f, int shift, const Lane& lane, int a, int x_begin, int x_end,
               int source_base) const;

    int m_capacity = 0;
    int m_first = 0; // first source index held
    std::vector<int> m_source;
    std::vector<int> m_start;
    std::vector<int> m_count;
    std::vector<int> m_j_begin;
    std::vector<int> m_j_end;
    std::vector<Lane> m_rest;    // the lanes of the envelopes
    std::vector<float> m_padded; // the sources of the direct lanes
};

} // namespace basso::morph::detail
