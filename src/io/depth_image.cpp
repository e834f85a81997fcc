#include "basso/io/depth_image.hpp"

#include "basso/core/error.hpp"
#include "basso/io/exr.hpp"
#include "basso/io/pfm.hpp"
#include "basso/io/png.hpp"
#include "io_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace basso::io {

namespace fs = std::filesystem;

bool is_depth_image(const fs::path& path)
{
    const std::string ext = detail::lower_extension(path);
    return ext == ".exr" || ext == ".png" || ext == ".pfm";
}

HeightField read_depth_image(const fs::path& path, std::optional<float> background)
{
    const std::string ext = detail::lower_extension(path);
    if (ext == ".exr")
        return read_exr(path, background);
    if (ext == ".png")
        return read_png(path, background);
    if (ext == ".pfm")
        return read_pfm(path, background);
    throw InputError(path.string(),
                     "unknown depth image type '" + ext + "' (basso reads .exr, .png and .pfm)");
}

void write_height_field(const fs::path& path, const HeightField& field)
{
    const std::string ext = detail::lower_extension(path);
    if (ext == ".exr")
        return write_exr(path, field);
    if (ext == ".pfm")
        return write_pfm(path, field);
    if (ext == ".png") {
        const float top = field.foreground_range().max;
        return write_png16(path, field, 0.0, top > 0.0f ? double(top) : 1.0);
    }
    throw InputError(path.string(),
                     "unknown output type '" + ext + "' (basso writes .exr, .pfm and .png)");
}

void write_surface(const fs::path& path, const HeightField& field)
{
    if (detail::lower_extension(path) == ".exr")
        return write_exr(path, field, BackgroundHeights::kept);
    HeightField everywhere = field;
    std::fill(everywhere.mask().begin(), everywhere.mask().end(), std::uint8_t{1});
    for (float& h : everywhere.heights())
        if (!std::isfinite(h))
            h = 0.0f;
    write_height_field(path, everywhere);
}

} // namespace basso::io
