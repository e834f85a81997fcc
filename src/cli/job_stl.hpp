#pragma once
// relief.stl for `basso run`: the relief as a closed, printable solid whose
// base costs a few triangles (a fan under the outline) instead of repeating
// the top's triangulation underneath.
#include "basso/core/height_field.hpp"

#include <filesystem>

namespace basso::cli {

/// Writes a binary STL of the whole grid (background cells at their height,
/// 0 for a relief) on a base `base_mm` (> 0) thick: top surface through the
/// cell centres, four side walls, a flat bottom at Z = min height - base.
/// A grid above `max_cells` cells is resampled down to about that many first.
/// Returns the number of triangles. Throws InputError(path, ...).
std::size_t write_relief_stl(const std::filesystem::path& path, const HeightField& relief,
                             double base_mm, int max_cells);

} // namespace basso::cli
