#pragma once
/// PNG depth images (8- and 16-bit grey levels) and RGB previews.
#include "basso/core/height_field.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace basso::io {

/// Reads a PNG as grey levels: heights are the raw levels, 0..255 for 8-bit
/// files (1-, 2- and 4-bit grey is expanded to 8 bits by libpng) and 0..65535
/// for 16-bit files. Colour files (RGB, RGBA, palette) use the mean of R, G
/// and B as the level, so a grey image saved as RGB reads as its grey levels.
/// Background cells: alpha == 0 (grey+alpha, RGBA, palette transparency), and
/// cells whose level equals `background` (default 0; pass NaN so that no level
/// is background). Background heights are stored as 0.
/// The pixel size is not known (1, pixel_known() false).
/// Throws InputError(path, ...) if the file is not a PNG, is damaged or
/// truncated, or its size fails check_grid_size.
HeightField read_png(const std::filesystem::path& path,
                     std::optional<float> background = std::nullopt);

/// Writes `field` as a grey PNG of `bits` (8 or 16) per pixel: height `lo`
/// maps to level 0 and `hi` to the largest level (255 or 65535), linearly,
/// rounded and clamped to that range. Background cells are written as level 0,
/// so a foreground cell at `lo` reads back as background with read_png's
/// default. Row 0 of the field is the top row of the image.
/// Written through OutputFile. Throws InputError(path, ...) if bits is not 8
/// or 16, lo/hi are not finite or hi <= lo, or the file cannot be written.
void write_png(const std::filesystem::path& path, const HeightField& field, int bits, double lo,
               double hi);
/// write_png with 16 bits per pixel.
void write_png16(const std::filesystem::path& path, const HeightField& field, double lo, double hi);

/// Writes an 8-bit RGB PNG: `rgb` holds width*height*3 bytes, row 0 first
/// (the top of the image), R G B per pixel. Written through OutputFile.
/// Throws InputError(path, ...) if the sizes do not match or fail
/// check_grid_size, or the file cannot be written.
void write_rgb_png(const std::filesystem::path& path, int width, int height,
                   const std::vector<std::uint8_t>& rgb);

} // namespace basso::io
