// The README's gallery picture of the plaque rest example (issue 14):
// `basso run` of examples/plaque_rest.toml without its rest operation
// (before) and with it (after); one row of four panels: the simulated cut
// and its deviation from the relief (blue = material left, red = gouge)
// before the tapered ball rest pass, then the same after it.
//
//   rest_gallery [OUT.png] [--dir DIR]     (default docs/example-plaque-rest.png)
//
// Prints one JSON line with the two runs' exit codes and the output.
#include "basso_process.hpp"

#include "basso/io/preview.hpp"

#include <png.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;
using basso::io::Image;

namespace {

std::string read_text(const fs::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

Image read_rgb(const fs::path& path)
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

/// Box-filtered to `width` pixels wide (the gallery's panels are 300).
Image scaled(const Image& in, int width)
{
    const double f = static_cast<double>(in.width) / width;
    Image out;
    out.width = width;
    out.height = std::max(1, static_cast<int>(in.height / f));
    out.rgb.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3);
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
                        sum += in.rgb[(static_cast<std::size_t>(yy) *
                                           static_cast<std::size_t>(in.width) +
                                       static_cast<std::size_t>(xx)) *
                                          3 +
                                      static_cast<std::size_t>(ch)];
                out.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)) *
                            3 +
                        static_cast<std::size_t>(ch)] =
                    static_cast<std::uint8_t>(n ? sum / n + 0.5 : 255);
            }
        }
    return out;
}

} // namespace

int main(int argc, char** argv)
{
    const fs::path examples = BASSO_SOURCE_EXAMPLES_DIR;
    fs::path out = examples.parent_path() / "docs" / "example-plaque-rest.png";
    fs::path dir = "rest_gallery_out";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--dir" && i + 1 < argc)
            dir = argv[++i];
        else
            out = a;
    }
    fs::create_directories(dir);
    std::string after = read_text(examples / "plaque_rest.toml");
    for (const std::string key : {"mesh = \"", "tools = \""})
        after.insert(after.find(key) + key.size(), examples.string() + "/");
    const std::string before = after.substr(0, after.rfind("[[operation]]"));
    std::ofstream(dir / "before.toml") << before;
    std::ofstream(dir / "after.toml") << after;
    const int a = bench::run_basso({"-q", "run", (dir / "before.toml").string(), "-o",
                                    (dir / "before").string()})
                      .exit;
    const int b = bench::run_basso(
                      {"-q", "run", (dir / "after.toml").string(), "-o", (dir / "after").string()})
                      .exit;
    if (a == 0 && b == 0) {
        Image row;
        for (const char* run : {"before", "after"})
            for (const char* file : {"cut.png", "deviation.png"})
                row = basso::io::side_by_side(row, scaled(read_rgb(dir / run / file), 300),
                                              row.width ? 4 : 0);
        basso::io::write_image_png(out, row);
    }
    std::printf(
        "{\"bench\":\"rest_gallery\",\"before_exit\":%d,\"after_exit\":%d,\"png\":\"%s\"}\n", a, b,
        out.string().c_str());
    return a == 0 && b == 0 ? 0 : 1;
}
