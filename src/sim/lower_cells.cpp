#include "sim_internal.hpp"

#include "basso/core/simd_clones.hpp"

#include <algorithm>

namespace basso::sim {

namespace {

// mm: a cell lowered by less does not mark its motion (MotionMarks). The map
// holds floats: where two motions reach the same depth (a chain's shared
// point), the later one may lower the cell by a rounding error, and which one
// does must not decide whose line a warning names.
constexpr double mark_tolerance = 1e-5;

// cells: a row this short is merged by the plain loop.
constexpr int short_row = 16;

} // namespace

// A long row: selects instead of branches, so that the loop vectorizes (this
// file is built without errno and traps, as sweep.cpp), the lanes not marked
// giving 0, which leaves removed (>= 0) and lowest (<= 0). A short row (most
// rows of a finishing program's short segments) keeps the plain loop: the
// vector loop's reductions and scalar remainder cost more there.
BASSO_SIMD_CLONES void lower_cells(const double* z, int n, std::int32_t motion, double bottom,
                                   float* heights, std::int32_t* owners, float& removed,
                                   float& lowest)
{
    if (n < short_row) {
        for (int c = 0; c < n; ++c) {
            if (!(z[c] < heights[c]))
                continue;
            if (heights[c] - z[c] > mark_tolerance) {
                const double floor_z = std::max(z[c], bottom);
                removed = std::max(removed, static_cast<float>(heights[c] - floor_z));
                lowest = std::min(lowest, static_cast<float>(z[c] - bottom));
            }
            heights[c] = static_cast<float>(z[c]);
            owners[c] = motion;
        }
        return;
    }
    float most = removed, least = lowest;
#pragma omp simd reduction(max : most) reduction(min : least)
    for (int c = 0; c < n; ++c) {
        const double h = heights[c];
        const bool lower = z[c] < h;
        const bool mark = lower & (h - z[c] > mark_tolerance);
        const float depth = static_cast<float>(h - std::max(z[c], bottom));
        const float below = static_cast<float>(z[c] - bottom);
        most = std::max(most, mark ? depth : 0.0f);
        least = std::min(least, mark ? below : 0.0f);
        heights[c] = lower ? static_cast<float>(z[c]) : heights[c];
        owners[c] = lower ? motion : owners[c];
    }
    removed = most;
    lowest = least;
}

} // namespace basso::sim
