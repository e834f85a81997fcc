#pragma once
// The galleries' shared parts (bench/rest_gallery, bench/coin_gallery): their
// command line, and their PNG panels (a job's PNG read back as RGB and
// box-filtered to a panel's width).
#include "basso/io/preview.hpp"

#include <png.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace gallery {

using basso::io::Image;

/// `[OUT.png] [--dir DIR]`: where the picture goes and the runs' folder.
struct Paths {
    std::filesystem::path out, dir;
};

inline Paths parse_paths(int argc, char** argv, Paths defaults)
{
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--dir" && i + 1 < argc)
            defaults.dir = argv[++i];
        else
            defaults.out = a;
    }
    return defaults;
}

inline Image read_rgb(const std::filesystem::path& path)
{
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str()))
        throw std::runtime_error("cannot read " + path.string());
    png.format = PNG_FORMAT_RGB;
    Image img;
    img.width = static_cast<int>(png.width);
    img.height = static_cast<int>(png.height);
    img.rgb.resize(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, img.rgb.data(), 0, nullptr))
        throw std::runtime_error("cannot decode " + path.string());
    return img;
}

/// Box-filtered to `width` pixels wide.
inline Image scaled(const Image& in, int width)
{
    const double f = static_cast<double>(in.width) / width;
    Image out;
    out.width = width;
    out.height = std::max(1, static_cast<int>(in.height / f));
    out.rgb.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3);
    auto at = [](const Image& im, int x, int y, int ch) {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(im.width) +
                static_cast<std::size_t>(x)) *
                   3 +
               static_cast<std::size_t>(ch);
    };
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            const int x0 = static_cast<int>(x * f),
                      x1 = std::max(x0 + 1, static_cast<int>((x + 1) * f));
            const int y0 = static_cast<int>(y * f),
                      y1 = std::max(y0 + 1, static_cast<int>((y + 1) * f));
            for (int ch = 0; ch < 3; ++ch) {
                double sum = 0;
                int n = 0;
                for (int yy = y0; yy < std::min(y1, in.height); ++yy)
                    for (int xx = x0; xx < std::min(x1, in.width); ++xx, ++n)
                        sum += in.rgb[at(in, xx, yy, ch)];
                out.rgb[at(out, x, y, ch)] = static_cast<std::uint8_t>(n ? sum / n + 0.5 : 255);
            }
        }
    return out;
}

} // namespace gallery
