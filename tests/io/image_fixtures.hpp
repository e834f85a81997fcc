#pragma once
/// Tiny independent encoders for the io tests: uncompressed EXR and PNG files
/// built byte by byte, so the readers are checked against the formats' specs
/// and not only against basso's own writers.
#include "basso/core/height_field.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace basso::test {

// ------------------------------------------------------------ little helpers

inline void put_u32_le(std::string& s, std::uint32_t v)
{
    for (int k = 0; k < 4; ++k)
        s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}
inline void put_u64_le(std::string& s, std::uint64_t v)
{
    for (int k = 0; k < 8; ++k)
        s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}
inline void put_u32_be(std::string& s, std::uint32_t v)
{
    for (int k = 3; k >= 0; --k)
        s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}
inline void put_f32_le(std::string& s, float f)
{
    std::uint32_t v = 0;
    std::memcpy(&v, &f, 4);
    put_u32_le(s, v);
}
inline void put_f64_le(std::string& s, double d)
{
    std::uint64_t v = 0;
    std::memcpy(&v, &d, 8);
    put_u64_le(s, v);
}

// ---------------------------------------------------------------------- EXR

/// One FLOAT channel of an uncompressed scan-line EXR; values row-major,
/// row 0 = the first scan line (lowest y, the top of the image).
struct ExrChannel {
    std::string name;
    std::vector<float> values;
};

/// Channels must be given sorted by name (as EXR stores them).
/// `pixel_mm` < 0 leaves the bassoPixelMm attribute out.
inline std::string make_exr(int width, int height, const std::vector<ExrChannel>& channels,
                            double pixel_mm = -1.0, int y_origin = 0)
{
    std::string s;
    put_u32_le(s, 20000630u); // magic 76 2f 31 01
    put_u32_le(s, 2u);        // version 2, scan lines
    const auto attribute = [&](const std::string& name, const std::string& type,
                               const std::string& value) {
        s += name;
        s.push_back('\0');
        s += type;
        s.push_back('\0');
        put_u32_le(s, static_cast<std::uint32_t>(value.size()));
        s += value;
    };
    std::string chlist;
    for (const auto& ch : channels) {
        chlist += ch.name;
        chlist.push_back('\0');
        put_u32_le(chlist, 2u);         // FLOAT
        chlist += std::string(4, '\0'); // pLinear + reserved
        put_u32_le(chlist, 1u);
        put_u32_le(chlist, 1u);
    }
    chlist.push_back('\0');
    std::string box;
    put_u32_le(box, 0u);
    put_u32_le(box, static_cast<std::uint32_t>(y_origin));
    put_u32_le(box, static_cast<std::uint32_t>(width - 1));
    put_u32_le(box, static_cast<std::uint32_t>(y_origin + height - 1));
    std::string one, centre, pixel;
    put_f32_le(one, 1.0f);
    put_f32_le(centre, 0.0f);
    put_f32_le(centre, 0.0f);
    put_f64_le(pixel, pixel_mm);
    attribute("channels", "chlist", chlist);
    attribute("compression", "compression", std::string(1, '\0'));
    attribute("dataWindow", "box2i", box);
    attribute("displayWindow", "box2i", box);
    attribute("lineOrder", "lineOrder", std::string(1, '\0'));
    attribute("pixelAspectRatio", "float", one);
    attribute("screenWindowCenter", "v2f", centre);
    attribute("screenWindowWidth", "float", one);
    if (pixel_mm >= 0.0 || pixel_mm != pixel_mm)
        attribute("bassoPixelMm", "double", pixel);
    s.push_back('\0');
    const std::size_t line_bytes = 8 + channels.size() * 4 * static_cast<std::size_t>(width);
    const std::size_t first_line = s.size() + 8 * static_cast<std::size_t>(height);
    for (int y = 0; y < height; ++y)
        put_u64_le(s, first_line + static_cast<std::size_t>(y) * line_bytes);
    for (int y = 0; y < height; ++y) {
        put_u32_le(s, static_cast<std::uint32_t>(y_origin + y));
        put_u32_le(s, static_cast<std::uint32_t>(line_bytes - 8));
        for (const auto& ch : channels)
            for (int x = 0; x < width; ++x)
                put_f32_le(s, ch.values[static_cast<std::size_t>(y) * width + x]);
    }
    return s;
}

// ---------------------------------------------------------------------- PNG

inline std::uint32_t crc32(const std::string& bytes)
{
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char b : bytes) {
        crc ^= b;
        for (int k = 0; k < 8; ++k)
            crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

inline std::string png_chunk(const std::string& type, const std::string& data)
{
    std::string s;
    put_u32_be(s, static_cast<std::uint32_t>(data.size()));
    s += type + data;
    put_u32_be(s, crc32(type + data));
    return s;
}

/// A PNG with the samples stored uncompressed (deflate "stored" blocks).
/// `samples` row-major, `channels` per pixel, row 0 = the first (top) row;
/// colour_type 0 grey, 2 RGB, 4 grey+alpha, 6 RGBA; bit_depth 8 or 16.
inline std::string make_png(int width, int height, int colour_type, int bit_depth,
                            const std::vector<unsigned>& samples)
{
    const int channels = colour_type == 0 ? 1 : colour_type == 2 ? 3 : colour_type == 4 ? 2 : 4;
    std::string raw;
    for (int r = 0; r < height; ++r) {
        raw.push_back('\0'); // filter: none
        for (int i = 0; i < width * channels; ++i) {
            const unsigned v = samples[static_cast<std::size_t>(r) * width * channels + i];
            if (bit_depth == 16)
                raw.push_back(static_cast<char>(v >> 8));
            raw.push_back(static_cast<char>(v & 0xff));
        }
    }
    std::string z = "\x78\x01";
    for (std::size_t pos = 0; pos < raw.size() || pos == 0; pos += 65535) {
        const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
        z.push_back(pos + n >= raw.size() ? '\x01' : '\x00');
        z.push_back(static_cast<char>(n & 0xff));
        z.push_back(static_cast<char>(n >> 8));
        z.push_back(static_cast<char>(~n & 0xff));
        z.push_back(static_cast<char>((~n >> 8) & 0xff));
        z += raw.substr(pos, n);
    }
    std::uint32_t a = 1, b = 0;
    for (unsigned char ch : raw) {
        a = (a + ch) % 65521u;
        b = (b + a) % 65521u;
    }
    put_u32_be(z, (b << 16) | a);
    std::string ihdr;
    put_u32_be(ihdr, static_cast<std::uint32_t>(width));
    put_u32_be(ihdr, static_cast<std::uint32_t>(height));
    ihdr.push_back(static_cast<char>(bit_depth));
    ihdr.push_back(static_cast<char>(colour_type));
    ihdr += std::string(3, '\0');
    return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + png_chunk("IDAT", z) +
           png_chunk("IEND", "");
}

// -------------------------------------------------------------- test fields

/// rows x cols, heights 0.5 + r + 0.01·c (every cell different), a few
/// background cells, pixel 0.25 mm stated.
inline HeightField patterned_field(int rows, int cols)
{
    HeightField f(rows, cols, 0.25);
    f.set_pixel_known(true);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            f.at(r, c) = 0.5f + float(r) + 0.01f * float(c);
            if ((r * 7 + c * 3) % 5 == 0)
                f.set_foreground(r, c, false);
        }
    f.clear_background();
    return f;
}

} // namespace basso::test
