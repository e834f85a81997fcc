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

/// Slope (height change per mm) along one axis at cell (r, c): central where
/// both neighbours are foreground, one-sided where only one is, else flat.
/// (dr, dc) is the step towards increasing coordinate on that axis.
double slope(const HeightField& f, int r, int c, int dr, int dc)
{
    const auto usable = [&](int rr, int cc) {
        return rr >= 0 && cc >= 0 && rr < f.rows() && cc < f.cols() && f.foreground(rr, cc);
    };
    const bool ahead = usable(r + dr, c + dc);
    const bool behind = usable(r - dr, c - dc);
    const double here = f.at(r, c);
    if (ahead && behind)
        return (f.at(r + dr, c + dc) - f.at(r - dr, c - dc)) / (2.0 * f.pixel());
    if (ahead)
        return (f.at(r + dr, c + dc) - here) / f.pixel();
    if (behind)
        return (here - f.at(r - dr, c - dc)) / f.pixel();
    return 0.0;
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
    for (int r = 0; r < field.rows(); ++r) {
        for (int c = 0; c < field.cols(); ++c) {
            std::uint8_t* px = image.rgb.data() + field.index(r, c) * 3;
            if (!field.foreground(r, c)) {
                std::copy(options.background.begin(), options.background.end(), px);
                continue;
            }
            // X grows with the column, Y with decreasing row (north is up).
            const double dzdx = k * slope(field, r, c, 0, 1);
            const double dzdy = k * slope(field, r, c, -1, 0);
            const double norm = std::sqrt(dzdx * dzdx + dzdy * dzdy + 1.0);
            double lambert = (-dzdx * light[0] - dzdy * light[1] + light[2]) / norm;
            if (!std::isfinite(lambert))
                lambert = 0.0;
            const double shade = options.ambient + (1.0 - options.ambient) * std::max(0.0, lambert);
            for (int ch = 0; ch < 3; ++ch)
                px[ch] = static_cast<std::uint8_t>(
                    std::clamp(std::lround(options.material[ch] * shade), 0L, 255L));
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
