#pragma once
/// The stock the simulator cuts: a block W x H x T mm whose top is Z = 0, its
/// lower-left top corner at X0 Y0 Z0, modelled as a z-map of square cells.
#include "basso/core/height_field.hpp"

#include <string>

namespace basso::sim {

struct StockSpec {
    double width = 0.0;     ///< X extent, mm
    double height = 0.0;    ///< Y extent, mm
    double thickness = 0.0; ///< Z extent, mm (the bottom is Z = -thickness)
    double pixel = 0.0;     ///< cell size, mm

    /// Cells across and down: round(size / pixel) when that is within 1e-6 of
    /// a whole number, else rounded up (the last cell overhangs the stock).
    int cols() const;
    int rows() const;
};

/// Parses "WxHxT" (mm, e.g. "80x54.5x10"). Throws InputError(source, ...)
/// unless there are three finite numbers > 0.
StockSpec parse_stock_size(const std::string& text, const std::string& source);

/// Checks pixel > 0 and the grid against check_grid_size. Throws InputError(source, ...).
void check_stock(const StockSpec& stock, const std::string& source);

/// Peak memory (bytes) of simulating on `stock`, beyond the program: the
/// z-map and its working copies (15 B a cell), the deviation maps of a
/// target of `target_cells` cells (0: none; 15 B a cell), and the
/// process's own ~10 MB. Fitted to `basso simulate`'s peak RSS at 0.6, 2.5
/// and 10 M cells (bench/memory_bench).
double estimated_simulation_bytes(const StockSpec& stock, double target_cells);

/// A fresh z-map of the stock: every cell at height 0 (the top), all foreground.
HeightField make_stock_map(const StockSpec& stock);

} // namespace basso::sim
