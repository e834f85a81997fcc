#pragma once
/// OpenEXR depth images: the format basso writes its reliefs in.
#include "basso/core/height_field.hpp"

#include <filesystem>
#include <optional>

namespace basso::io {

/// What an EXR holds in "Y" for a background cell (A < 0.5): `zeroed`, the
/// convention for reliefs (no material there), or `kept`, the cell's own
/// height, for surfaces defined on every cell such as the CL surface.
enum class BackgroundHeights { zeroed, kept };

/// Reads one height channel of a scan-line or tiled OpenEXR file (first part).
/// Channel choice: "Z", else "Y", else "R", else the only channel there is.
/// Background cells: non-finite values; cells equal to `background` when one
/// is given; and, when the file has a channel "A" (as basso writes it), cells
/// with A < 0.5. Background heights are stored as 0, except that with
/// BackgroundHeights::kept the height of a cell that is background only by
/// its A is kept.
/// A double attribute "bassoPixelMm" (written by write_exr) sets the pixel size
/// in mm and pixel_known(); without it the pixel is 1 and not known.
/// Heights are taken as they are (mm for files basso wrote).
/// Throws InputError(path, ...) if the file cannot be opened, is damaged or
/// truncated, holds no usable channel (the message lists the channels found),
/// uses subsampled channels, or its size fails check_grid_size.
HeightField read_exr(const std::filesystem::path& path,
                     std::optional<float> background = std::nullopt,
                     BackgroundHeights background_heights = BackgroundHeights::zeroed);

/// Writes `field` as a run-length-coded scan-line EXR: channel "Y" (FLOAT,
/// heights in mm, background written as 0 or, with BackgroundHeights::kept,
/// as stored, a non-finite one as 0), channel "A" (HALF, 1 = foreground,
/// 0 = background) and, when field.pixel_known(), the double attribute
/// "bassoPixelMm". Row 0 of the field is the top row of the image.
/// Written through OutputFile: on failure no file is left behind.
/// Throws InputError(path, ...) if the field is empty or the file cannot be written.
void write_exr(const std::filesystem::path& path, const HeightField& field,
               BackgroundHeights background_heights = BackgroundHeights::zeroed);

} // namespace basso::io
