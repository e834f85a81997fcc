#pragma once
// Internal to the simulator: what each motion did to the stock.
#include "basso/sim/simulate.hpp"

#include <cstdint>
#include <vector>

namespace basso::sim {

/// Per motion: deepest material removed and deepest excursion below the
/// stock bottom (mm, >= 0). One per thread, merged by max.
struct MotionMarks {
    explicit MotionMarks(std::size_t motions) : removed(motions, 0.0f), below(motions, 0.0f) {}
    void note(int motion, float removed_mm, float below_mm)
    {
        auto& r = removed[static_cast<std::size_t>(motion)];
        auto& b = below[static_cast<std::size_t>(motion)];
        r = r > removed_mm ? r : removed_mm;
        b = b > below_mm ? b : below_mm;
    }
    static MotionMarks merge(const std::vector<MotionMarks>& parts);

    std::vector<float> removed;
    std::vector<float> below;
};

/// One row's cells against a segment's sweep: each of the n cells whose
/// sweep height z[i] (mm, +inf out of reach) is below heights[i] takes it
/// (as a float) and owners[i] = motion. removed and lowest take, over the
/// cells lowered by more than a rounding error, the deepest cut into the
/// stock above `bottom` (mm, max with removed) and the lowest z - bottom (mm,
/// min with lowest), as MotionMarks::note wants them.
void lower_cells(const double* z, int n, std::int32_t motion, double bottom, float* heights,
                 std::int32_t* owners, float& removed, float& lowest);

/// Fills result.warnings and result.stats.warning_counts.
void collect_warnings(const gcode::Program& program, const tool::Cutter& cutter,
                      const MotionMarks& marks, const SimOptions& options, SimResult& result);

} // namespace basso::sim
