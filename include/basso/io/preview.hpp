#pragma once
/// Shaded previews of height fields (PNG), for people to look at a relief.
#include "basso/core/height_field.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace basso::io {

/// An 8-bit RGB image, row 0 at the top, R G B per pixel.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb; // width * height * 3 bytes
};

struct PreviewOptions {
    /// Heights are multiplied by this before the normals are taken, to bring
    /// out shallow reliefs (1 = true proportions, heights and pixel in mm).
    double vertical_exaggeration = 1.0;
    /// Share of light that reaches every face, lit or not (0..1).
    double ambient = 0.25;
    /// Light from the north-west (upper left of the image), this many degrees
    /// above the horizon.
    double light_elevation_deg = 45.0;
    std::array<std::uint8_t, 3> material{230, 222, 205};   // fully lit colour
    std::array<std::uint8_t, 3> background{110, 110, 110}; // neutral grey
};

/// One pixel per cell: Lambert shading of the surface, normals from central
/// differences in mm (one-sided next to the edge or to background cells;
/// flat where a cell has no foreground neighbour on an axis). Background
/// cells get options.background.
/// Throws InputError("preview", ...) if the field is empty or the options are
/// not finite (exaggeration must be > 0, ambient in [0, 1]).
Image render_shaded(const HeightField& field, const PreviewOptions& options = {});

/// `left` and `right` next to each other, `gap` pixels apart, tops aligned;
/// the rest is filled with `fill`. Either may be empty.
Image side_by_side(const Image& left, const Image& right, int gap = 8,
                   std::array<std::uint8_t, 3> fill = {255, 255, 255});

/// Writes an Image as an RGB PNG through OutputFile. Throws InputError(path, ...).
void write_image_png(const std::filesystem::path& path, const Image& image);

/// write_image_png(path, render_shaded(field, options)).
void write_preview_png(const std::filesystem::path& path, const HeightField& field,
                       const PreviewOptions& options = {});

} // namespace basso::io
