#pragma once
/// One entry point for every depth-image format basso reads and writes.
#include "basso/core/height_field.hpp"

#include <filesystem>
#include <optional>

namespace basso::io {

/// True if the extension (case-insensitive) is one read_depth_image knows:
/// .exr, .png, .pfm.
bool is_depth_image(const std::filesystem::path& path);

/// Reads a depth image, choosing the reader by extension (case-insensitive):
/// .exr -> read_exr, .png -> read_png, .pfm -> read_pfm. `background` is
/// passed on; std::nullopt keeps each format's default (EXR/PFM: only
/// non-finite values and EXR's mask are background; PNG: level 0).
/// Throws InputError(path, ...) for an unknown extension or a bad file.
HeightField read_depth_image(const std::filesystem::path& path,
                             std::optional<float> background = std::nullopt);

/// Writes a height field, choosing the format by extension: .exr ->
/// write_exr (keeps heights, mask and pixel size), .pfm -> write_pfm
/// (background as NaN), .png -> write_png16 with lo = 0 and hi = the highest
/// foreground height (1 if that is not above 0).
/// Throws InputError(path, ...) for an unknown extension or a write failure.
void write_height_field(const std::filesystem::path& path, const HeightField& field);

/// Writes a surface defined on every cell, background included (the CL
/// surface): as write_height_field, but every cell's height is written.
/// .exr: background heights in "Y" (BackgroundHeights::kept), the mask still
/// in "A" for information; .pfm and .png, which have no mask: every cell as
/// foreground (a PNG from 0 to the highest height), non-finite heights as 0.
/// Throws as write_height_field.
void write_surface(const std::filesystem::path& path, const HeightField& field);

} // namespace basso::io
