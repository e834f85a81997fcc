#pragma once
// Pieces of `basso mill` (internal to the CLI): placing the relief in
// machine Z, choosing the sampling, the time estimate and drawing the
// toolpath preview.
#include "basso/core/height_field.hpp"
#include "basso/gcode/post.hpp"
#include "basso/tool/cutter.hpp"
#include "basso/toolpath/toolpath.hpp"

#include "common.hpp"

#include "basso/toolpath/plan.hpp"

#include <string>

namespace basso::cli {

/// Heights h (>= 0, background 0) to machine Z = h - max h; a die is Z = -h
/// mirrored in X (its background at Z0). Mask and pixel are kept (mirrored too).
HeightField place_relief(const HeightField& relief, bool die);

/// The machine grid when --grid is not given (toolpath::machine_grid): the
/// relief's own grid (resampled only if machine_grid asked for a
/// refinement, which it no longer does). Says on stderr what it chose for
/// axis rasters (`raster`, angle a multiple of 90 deg: lines on rows of cell
/// centres or between them) unless `quiet`. Throws InputError("--stepover", ...).
HeightField to_machine_grid(const HeightField& relief, double stepover_mm, bool raster,
                            double angle_deg, bool quiet);

/// The machining time (s) of `program` by the one estimator
/// (sim::estimate_time, with post.machine): the program is written with
/// `post`, parsed back and estimated file by file (summed), so the figure is
/// that of the G-code as written (arcs the post cannot take as lines, splines
/// split, rounding) and equals what `basso simulate` reports for it. Emitting
/// and parsing once more is cheaper than a second, approximate converter.
double estimate_seconds(const toolpath::Program& program, const gcode::Post& post);

/// Draws every feed move of `program` (blue) and rapid (red) over the shaded
/// relief, one image pixel per cell, and writes it as PNG. Throws InputError.
void write_toolpath_png(const std::string& path, const HeightField& relief_z,
                        const toolpath::Program& program);

/// Planning `job` on a machine grid of rows x cols cells of pixel_mm must
/// fit `budget` (toolpath::estimated_planning_bytes: the stepover sets how
/// many raster points are held); throws InputError(setting, ...) saying
/// which stepover would fit.
void require_planning_memory(const MemoryBudget& budget, int rows, int cols, double pixel_mm,
                             const toolpath::MillJob& job, const std::string& setting);

} // namespace basso::cli
