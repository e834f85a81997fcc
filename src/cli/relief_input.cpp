#include "relief_input.hpp"

#include "basso/core/error.hpp"
#include "basso/core/units.hpp"
#include "basso/io/depth_image.hpp"
#include "basso/io/mesh.hpp"
#include "basso/io/rasterize.hpp"
#include "basso/morph/resample.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace basso::cli {

namespace {

/// The relief of a rows x cols grid must fit the memory budget. `setting`
/// says what made it that big: "width" (columns), "pixel" (mm) or the input
/// file (an image's own grid).
void check_relief_memory(const ReliefInputOptions& options, double rows, double cols,
                         double pixel_mm)
{
    if (!options.relief_bytes)
        return;
    const double bytes = options.relief_bytes(rows * cols);
    const std::string cells = cells_text(cols, rows);
    if (options.grid.pixel_mm && !options.width_px) {
        require_memory(
            options.memory, bytes, "pixel",
            "a grid of " + number_text(pixel_mm) + " mm cells (" + cells + ")", [&](double share) {
                return "cells of " + coarser_pixel(pixel_mm, share) + " mm or larger fit";
            });
        return;
    }
    const std::string setting = options.width_px ? "width" : options.path.string();
    const std::string what =
        options.width_px ? std::to_string(*options.width_px) + " px wide (" + cells + ")" : cells;
    require_memory(options.memory, bytes, setting, what, [&](double share) {
        const double w = std::floor(cols * std::sqrt(share) / 100.0) * 100.0;
        return "at most " + std::to_string(static_cast<long long>(std::max(100.0, w))) +
               " px wide fits";
    });
}

HeightField load_mesh(const ReliefInputOptions& options, const Progress& progress)
{
    progress.update("reading mesh", 0.0);
    const io::Mesh mesh = io::read_mesh(options.path);
    progress.done("reading mesh");
    io::RasterOptions raster;
    if (options.background)
        throw InputError("background", "applies to depth images, not to meshes");
    raster.view = io::parse_view(options.view.value_or("+z"), "view");
    raster.width_px = options.width_px.value_or(default_mesh_width_px);
    if (options.grid.pixel_mm)
        raster.pixel_mm = require_positive(*options.grid.pixel_mm, "pixel");
    const io::RasterSize size = [&] {
        try {
            return io::raster_size(mesh, raster);
        } catch (const InputError& e) { // a grid too large: the setting that made it so
            if (e.source() != "rasterize")
                throw;
            throw InputError(options.grid.pixel_mm ? "pixel" : "width", e.problem());
        }
    }();
    check_relief_memory(options, size.rows, size.cols, size.pixel);
    if (options.before_relief) // --size-mm scales the model: its width is then the relief's
        options.before_relief(size.rows, size.cols,
                              options.grid.size_mm ? *options.grid.size_mm / size.cols
                                                   : size.pixel);
    progress.update("rasterizing", 0.0);
    HeightField field = io::rasterize(mesh, raster);
    progress.done("rasterizing");
    if (options.grid.size_mm) {
        // A physical width for a mesh scales the whole model, heights too.
        const double scale =
            require_positive(*options.grid.size_mm, "size") / (field.cols() * field.pixel());
        for (float& h : field.heights())
            h = static_cast<float>(h * scale);
        field.set_pixel(field.pixel() * scale);
    }
    return field;
}

HeightField load_image(const ReliefInputOptions& options)
{
    if (options.view)
        throw InputError("view", "applies to meshes; a depth image has its own view");
    HeightField field = io::read_depth_image(options.path, options.background);
    options.grid.apply(field);
    if (options.width_px && *options.width_px != field.cols()) {
        if (*options.width_px < 2)
            throw InputError("width", "must be at least 2");
        const double scale = double(*options.width_px) / field.cols();
        check_relief_memory(options, std::ceil(field.rows() * scale), *options.width_px,
                            field.pixel() / scale);
        if (options.before_relief && field.pixel_known())
            options.before_relief(std::ceil(field.rows() * scale), *options.width_px,
                                  field.pixel() / scale);
        const double pixel = field.pixel() * field.cols() / *options.width_px;
        const bool known = field.pixel_known();
        field = morph::resample(field, pixel);
        field.set_pixel_known(known);
    } else {
        check_relief_memory(options, field.rows(), field.cols(), field.pixel());
        if (options.before_relief && field.pixel_known())
            options.before_relief(field.rows(), field.cols(), field.pixel());
    }
    return field;
}

} // namespace

HeightField load_relief_input(const ReliefInputOptions& options, const Progress& progress)
{
    if (options.width_px && *options.width_px < 1)
        throw InputError("width", "must be a positive number of pixels");
    if (io::is_depth_image(options.path))
        return load_image(options);
    return load_mesh(options, progress);
}

} // namespace basso::cli
