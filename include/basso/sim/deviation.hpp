#pragma once
/// Comparing a simulated cut with the relief it was meant to make.
#include "basso/core/height_field.hpp"
#include "basso/gcode/parser.hpp"
#include "basso/sim/simulate.hpp"

#include <cstdint>
#include <vector>

namespace basso::sim {

/// The relief placed as `basso mill` places it: its highest foreground point
/// at Z = 0, its lowest foreground point and its background at Z = -depth_mm
/// (foreground heights scaled linearly in between; a flat relief sits at 0).
/// Same grid and pixel as `relief`. Throws InputError("depth", ...) unless
/// depth_mm is finite and > 0, InputError("target", ...) if relief is empty.
HeightField place_target(const HeightField& relief, double depth_mm);

struct GougeLine {
    int line = 0;          ///< program line
    double depth = 0.0;    ///< deepest gouge it leaves (mm, > 0)
    std::size_t cells = 0; ///< target cells it gouges
};

struct Deviation {
    /// On the target's grid: gouge = max(0, target - cut), leftover =
    /// max(0, cut - target), mm.
    HeightField gouge;
    HeightField leftover;
    double tolerance = 0.0;     ///< mm: smaller deviations count as on target
    double max_gouge = 0.0;     ///< mm
    double max_leftover = 0.0;  ///< mm
    double mean_leftover = 0.0; ///< mm over all cells
    double rms = 0.0;           ///< mm, of cut - target over all cells
    std::size_t cells = 0;
    std::size_t gouged_cells = 0;   ///< gouge > tolerance
    std::size_t leftover_cells = 0; ///< leftover > tolerance
    std::vector<GougeLine> lines;   ///< lines that gouge, deepest first
};

/// Compares `result.cut` with `target` (Z values, e.g. from place_target).
/// Each target cell centre samples the nearest simulated cell; cells outside
/// the simulated stock compare with the uncut top (Z = 0). Gouges are blamed
/// on the motion that last lowered the cell. tolerance_mm >= 0.
Deviation compare_with_target(const SimResult& result, const gcode::Program& program,
                              const HeightField& target, double tolerance_mm);

/// RGB bytes (rows x cols x 3) of a heat map: white on target, blue where
/// material is left, red where the cut gouged, darker with the amount
/// (full colour at `scale_mm`; 0 = the largest deviation).
std::vector<std::uint8_t> heat_map_rgb(const Deviation& deviation, double scale_mm = 0.0);

} // namespace basso::sim
