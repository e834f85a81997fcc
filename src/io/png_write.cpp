#include "png_write.hpp"

#include "basso/core/error.hpp"
#include "basso/core/height_field.hpp"
#include "basso/core/output_file.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace basso::io::detail {

namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v)
{
    for (int shift = 24; shift >= 0; shift -= 8)
        out.push_back(static_cast<std::uint8_t>(v >> shift));
}

/// One chunk: length, type, data, CRC-32 of type and data (PNG spec, 5.3).
void put_chunk(std::vector<std::uint8_t>& out, const char (&type)[5], const std::uint8_t* data,
               std::size_t size)
{
    put_u32(out, static_cast<std::uint32_t>(size));
    const std::size_t type_at = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data, data + size);
    put_u32(out, libdeflate_crc32(0, out.data() + type_at, size + 4));
}

/// Every row behind its filter byte, Up filtered (each byte less the one
/// above it; the top row as it is): fast, and as small as the adaptive
/// filters to within a few percent on shaded renders.
std::vector<std::uint8_t> up_filtered(const std::vector<std::uint8_t>& pixels, int height,
                                      std::size_t row_bytes)
{
    std::vector<std::uint8_t> out(static_cast<std::size_t>(height) * (row_bytes + 1));
    for (int r = 0; r < height; ++r) {
        const std::uint8_t* row = pixels.data() + static_cast<std::size_t>(r) * row_bytes;
        std::uint8_t* dst = out.data() + static_cast<std::size_t>(r) * (row_bytes + 1);
        dst[0] = r > 0 ? 2 : 0; // Up; None for the top row (Up over nothing is the same)
        if (r == 0) {
            std::copy_n(row, row_bytes, dst + 1);
            continue;
        }
        const std::uint8_t* above = row - row_bytes;
        for (std::size_t i = 0; i < row_bytes; ++i)
            dst[1 + i] = static_cast<std::uint8_t>(row[i] - above[i]);
    }
    return out;
}

struct CompressorDeleter {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

} // namespace

void write_png_image(const std::filesystem::path& path, int width, int height, int bit_depth,
                     PngColour colour, const std::vector<std::uint8_t>& pixels,
                     std::size_t row_bytes)
{
    check_grid_size(height, width, path.string());
    const std::vector<std::uint8_t> filtered = up_filtered(pixels, height, row_bytes);
    // Level 1: speed over the last few percent of size (a preview).
    const std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor(
        libdeflate_alloc_compressor(1));
    if (!compressor)
        throw InputError(path.string(), "out of memory starting the PNG compressor");
    std::vector<std::uint8_t> stream(
        libdeflate_zlib_compress_bound(compressor.get(), filtered.size()));
    stream.resize(libdeflate_zlib_compress(compressor.get(), filtered.data(), filtered.size(),
                                           stream.data(), stream.size()));
    if (stream.empty())
        throw InputError(path.string(), "cannot compress the PNG image");

    std::vector<std::uint8_t> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    file.reserve(stream.size() + 1024);
    std::vector<std::uint8_t> header;
    put_u32(header, static_cast<std::uint32_t>(width));
    put_u32(header, static_cast<std::uint32_t>(height));
    header.insert(header.end(), {static_cast<std::uint8_t>(bit_depth),
                                 static_cast<std::uint8_t>(colour), 0, 0, 0});
    put_chunk(file, "IHDR", header.data(), header.size());
    constexpr std::size_t max_chunk = std::size_t{1} << 30; // a chunk holds < 2^31 bytes
    for (std::size_t at = 0; at < stream.size(); at += max_chunk)
        put_chunk(file, "IDAT", stream.data() + at, std::min(max_chunk, stream.size() - at));
    put_chunk(file, "IEND", nullptr, 0);

    OutputFile out(path);
    std::FILE* f = std::fopen(out.temp_path().c_str(), "wb");
    if (!f)
        throw InputError(path.string(), std::string("cannot write: ") + std::strerror(errno));
    const bool written = std::fwrite(file.data(), 1, file.size(), f) == file.size();
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed)
        throw InputError(path.string(), "cannot write (disk full?)");
    out.commit();
}

} // namespace basso::io::detail
