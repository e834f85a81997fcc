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

/// Writes PNG chunks to a file, each as length, type, data and the CRC-32
/// of type and data (PNG spec, 5.3); remembers a failed write.
class ChunkWriter {
public:
    explicit ChunkWriter(std::FILE* file) : m_file(file) {}
    void bytes(const std::uint8_t* data, std::size_t size)
    {
        if (size > 0)
            m_ok = m_ok && std::fwrite(data, 1, size, m_file) == size;
    }
    void u32(std::uint32_t v)
    {
        const std::uint8_t b[4] = {static_cast<std::uint8_t>(v >> 24),
                                   static_cast<std::uint8_t>(v >> 16),
                                   static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)};
        bytes(b, 4);
    }
    void chunk(const char (&type)[5], const std::uint8_t* data, std::size_t size)
    {
        u32(static_cast<std::uint32_t>(size));
        const auto* name = reinterpret_cast<const std::uint8_t*>(type);
        bytes(name, 4);
        bytes(data, size);
        const std::uint32_t crc = libdeflate_crc32(0, name, 4);
        // (libdeflate_crc32 of a null buffer is the initial value, not crc.)
        u32(size > 0 ? libdeflate_crc32(crc, data, size) : crc);
    }
    bool ok() const { return m_ok; }

private:
    std::FILE* m_file;
    bool m_ok = true;
};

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

    std::array<std::uint8_t, 13> header{};
    for (int i = 0; i < 4; ++i) { // width and height, big-endian
        header[i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(width) >> (24 - 8 * i));
        header[4 + i] =
            static_cast<std::uint8_t>(static_cast<std::uint32_t>(height) >> (24 - 8 * i));
    }
    header[8] = static_cast<std::uint8_t>(bit_depth);
    header[9] = static_cast<std::uint8_t>(colour); // then compression, filter, interlace: 0

    OutputFile out(path);
    std::FILE* f = std::fopen(out.temp_path().c_str(), "wb");
    if (!f)
        throw InputError(path.string(), std::string("cannot write: ") + std::strerror(errno));
    ChunkWriter w(f);
    static constexpr std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    w.bytes(signature, sizeof signature);
    w.chunk("IHDR", header.data(), header.size());
    constexpr std::size_t max_chunk = std::size_t{1} << 30; // a chunk holds < 2^31 bytes
    for (std::size_t at = 0; at < stream.size(); at += max_chunk)
        w.chunk("IDAT", stream.data() + at, std::min(max_chunk, stream.size() - at));
    w.chunk("IEND", nullptr, 0);
    const bool closed = std::fclose(f) == 0;
    if (!w.ok() || !closed)
        throw InputError(path.string(), "cannot write (disk full?)");
    out.commit();
}

} // namespace basso::io::detail
