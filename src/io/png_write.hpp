#pragma once
/// Writing PNG files (not a public header): the format's chunks around one
/// zlib stream that libdeflate compresses. libpng reads them (png.cpp); the
/// writer is ours because libpng deflates through zlib, and on the 1680 x
/// 1500 shaded renders of a 1600-px job libdeflate's level 1 takes 34-38 ms
/// where zlib's takes 74-82 ms, for a file of about the same size.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace basso::io::detail {

enum class PngColour : std::uint8_t { grey = 0, rgb = 2 };

/// Writes `pixels` (height rows of row_bytes, top row first, 16-bit samples
/// big-endian) as a PNG of width x height at bit_depth 8 or 16, each row Up
/// filtered, through an OutputFile (nothing is left behind on failure).
/// Throws InputError(path, ...) when the file cannot be written.
void write_png_image(const std::filesystem::path& path, int width, int height, int bit_depth,
                     PngColour colour, const std::vector<std::uint8_t>& pixels,
                     std::size_t row_bytes);

} // namespace basso::io::detail
