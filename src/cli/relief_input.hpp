#pragma once
/// Loading what a relief is made from: a mesh (rasterized) or a depth image.
#include "basso/core/height_field.hpp"
#include "basso/core/progress.hpp"
#include "common.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace basso::cli {

struct ReliefInputOptions {
    std::filesystem::path path;
    std::optional<std::string> view; ///< meshes: viewing axis (default +z)
    std::optional<int> width_px;     ///< meshes: columns; images: resample to
    std::optional<float> background; ///< images: background level
    GridSizeOptions grid;            ///< physical size (--pixel / --size-mm)
    /// The relief's peak memory for a grid of this many cells (0: not
    /// checked), held against `memory` before the grid is made.
    std::function<double(double cells)> relief_bytes;
    MemoryBudget memory;
    /// Called with the relief's size (cells, and mm a cell, after
    /// GridSizeOptions) once it is known and before the grid is made, for
    /// the steps after the relief to check that they fit. Not called for a
    /// depth image that does not say its pixel size.
    std::function<void(double rows, double cols, double pixel_mm)> before_relief;
};

/// Default columns when a mesh is rasterized without --width-px or --pixel.
constexpr int default_mesh_width_px = 800;

/// Reads a depth image (.exr .png .pfm) or rasterizes a mesh (.stl .obj .off
/// .ply). Meshes: --pixel is the raster cell in model units (mm), --size-mm
/// scales the model uniformly so the grid is that wide. Images keep their grid
/// unless --width-px resamples it (bicubic). Throws InputError naming the
/// setting in neutral words ("view", "background", "width", "pixel", "size";
/// GridSizeOptions::apply says "--pixel" / "--size-mm"), for the relief
/// command and a job to name their own way; "width" / "pixel" / the file
/// also when the relief would need more memory than the budget.
HeightField load_relief_input(const ReliefInputOptions& options, const Progress& progress);

} // namespace basso::cli
