#include "basso/io/preview.hpp"

#include "basso/core/error.hpp"
#include "basso/io/png.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace basso::io {

namespace {

void check_options(const HeightField& field, const PreviewOptions& options)
{
    if (field.empty())
        throw InputError("preview", "nothing to draw: the height field is empty");
    if (!std::isfinite(options.vertical_exaggeration) || options.vertical_exaggeration <= 0.0)
        throw InputError("preview", "vertical exaggeration must be > 0, not " +
                                        std::to_string(options.vertical_exaggeration));
    if (!(options.ambient >= 0.0 && options.ambient <= 1.0))
        throw InputError("preview",
                         "ambient light must be in [0, 1], not " + std::to_string(options.ambient));
    if (!std::isfinite(options.light_elevation_deg))
        throw InputError("preview", "light elevation must be a finite angle");
}

/// Slope (height change per mm) across three cells of one axis (behind,
/// here, ahead, towards increasing coordinate): central where both
/// neighbours are foreground, one-sided where only one is, else flat.
double slope(bool behind, float z_behind, double here, bool ahead, float z_ahead, double pixel)
{
    if (ahead && behind)
        return (z_ahead - z_behind) / (2.0 * pixel);
    if (ahead)
        return (z_ahead - here) / pixel;
    if (behind)
        return (here - z_behind) / pixel;
    return 0.0;
}

/// round(x) for x >= 0 (std::lround's result, without its library call).
int round_non_negative(double x)
{
    return x < 0.5 ? 0 : static_cast<int>(x + 0.5);
}

} // namespace

Image render_shaded(const HeightField& field, const PreviewOptions& options)
{
    check_options(field, options);
    const double pi = std::acos(-1.0);
    const double elevation = options.light_elevation_deg * pi / 180.0;
    // Towards the light: north-west (X west = -1, Y north = +1), then up.
    const double flat = std::cos(elevation) / std::sqrt(2.0);
    const double light[3] = {-flat, flat, std::sin(elevation)};
    const double k = options.vertical_exaggeration;

    Image image{field.cols(), field.rows(), {}};
    image.rgb.resize(field.size() * 3);
    const int rows = field.rows(), cols = field.cols();
    const double pixel = field.pixel();
    const float* z = field.heights().data();
    const std::uint8_t* fg = field.mask().data();
    // A row at a time through raw pointers: the 1600-px job shades 6 M cells.
    for (int r = 0; r < rows; ++r) {
        const std::size_t at = static_cast<std::size_t>(r) * cols;
        // Y grows with decreasing row (north is up): "ahead" on Y is the row above.
        const std::size_t north = r > 0 ? at - cols : at, south = r + 1 < rows ? at + cols : at;
        const bool has_north = r > 0, has_south = r + 1 < rows;
        std::uint8_t* px = image.rgb.data() + at * 3;
        for (int c = 0; c < cols; ++c, px += 3) {
            const std::size_t i = at + c;
            if (!fg[i]) {
                std::copy(options.background.begin(), options.background.end(), px);
                continue;
            }
            const bool east = c + 1 < cols && fg[i + 1], west = c > 0 && fg[i - 1];
            const bool up = has_north && fg[north + c], down = has_south && fg[south + c];
            const double dzdx =
                k * slope(west, west ? z[i - 1] : 0.0f, z[i], east, east ? z[i + 1] : 0.0f, pixel);
            const double dzdy = k * slope(down, down ? z[south + c] : 0.0f, z[i], up,
                                          up ? z[north + c] : 0.0f, pixel);
            const double norm = std::sqrt(dzdx * dzdx + dzdy * dzdy + 1.0);
            double lambert = (-dzdx * light[0] - dzdy * light[1] + light[2]) / norm;
            if (!std::isfinite(lambert))
                lambert = 0.0;
            const double shade = options.ambient + (1.0 - options.ambient) * std::max(0.0, lambert);
            for (int ch = 0; ch < 3; ++ch)
                px[ch] = static_cast<std::uint8_t>(
                    std::min(255, round_non_negative(options.material[ch] * shade)));
        }
    }
    return image;
}

Image side_by_side(const Image& left, const Image& right, int gap, std::array<std::uint8_t, 3> fill)
{
    gap = std::max(gap, 0);
    const int offset = left.width + (left.width > 0 && right.width > 0 ? gap : 0);
    Image out{offset + right.width, std::max(left.height, right.height), {}};
    out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
    for (std::size_t i = 0; i < out.rgb.size(); i += 3)
        std::copy(fill.begin(), fill.end(), out.rgb.begin() + static_cast<std::ptrdiff_t>(i));
    const auto paste = [&](const Image& part, int x0) {
        const std::size_t row_bytes = static_cast<std::size_t>(part.width) * 3;
        for (int r = 0; r < part.height; ++r)
            std::copy_n(part.rgb.begin() + static_cast<std::ptrdiff_t>(r * row_bytes), row_bytes,
                        out.rgb.begin() + static_cast<std::ptrdiff_t>(
                                              (static_cast<std::size_t>(r) * out.width + x0) * 3));
    };
    paste(left, 0);
    paste(right, offset);
    return out;
}

void write_image_png(const std::filesystem::path& path, const Image& image)
{
    write_rgb_png(path, image.width, image.height, image.rgb);
}

void write_preview_png(const std::filesystem::path& path, const HeightField& field,
                       const PreviewOptions& options)
{
    write_image_png(path, render_shaded(field, options));
}

} // namespace basso::io
