#pragma once
// Internal: the 2D max-plus dilation shared by the CL surface and the opening.
#include "basso/core/height_field.hpp"
#include "basso/morph/footprint.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace basso::morph::detail {

/// Per output row, the column ranges [begin, end) that are wanted.
using RowIntervals = std::vector<std::vector<std::pair<int, int>>>;

/// The wanted cells of a row-major mask (nonzero = wanted) as intervals;
/// intervals closer than `merge_gap` columns are merged (one envelope over a
/// short gap is cheaper than two).
RowIntervals intervals_of(const std::vector<std::uint8_t>& wanted, int rows, int cols,
                          int merge_gap);

/// out (out_rows x out_cols, row-major) updated by max:
///   out(Y, X) = max(out(Y, X), src(r, c) - t(d))
/// for every source cell (r, c), placed at (r + offset, c + offset) of out,
/// and every footprint offset d = (X, Y) - (r + offset, c + offset).
/// Non-finite sources (-inf) hold no material and are skipped. arg (may be
/// null): where a value rose, the source's index r * cols + c. wanted (may be
/// null): only these output cells need be right (others may hold anything).
void dilate(const float* src, int rows, int cols, int offset, const Footprint& footprint,
            float* out, int* arg, int out_rows, int out_cols, const RowIntervals* wanted = nullptr);

/// The heights that hold material: stored heights, a non-finite background
/// height as 0. Throws InputError(source, ...) for an empty field or a
/// non-finite foreground height.
std::vector<float> material_heights(const HeightField& field, const char* source);
/// The same without a copy when every stored height holds material (the
/// usual case): the field's own heights, else `storage` filled as above.
const float* material_heights(const HeightField& field, const char* source,
                              std::vector<float>& storage);

} // namespace basso::morph::detail
