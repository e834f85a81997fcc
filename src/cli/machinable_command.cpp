// basso machinable: open a relief by the cutter's shape: what the tool can cut.
#include "app.hpp"
#include "common.hpp"

#include "basso/core/error.hpp"
#include "basso/core/units.hpp"
#include "basso/io/depth_image.hpp"
#include "basso/io/png.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/morph/resample.hpp"
#include "basso/tool/tool_library.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <vector>

namespace basso::cli {

namespace {

struct MachinableOptions {
    std::string input;
    std::string tool;
    std::string tools;
    GridSizeOptions grid;
    std::optional<double> depth;
    std::optional<double> resample;
    std::string cl;
    std::string unreachable;
    std::string output;
};

/// Leftover thinner than this (mm) counts as cut: below any machine's resolution.
constexpr double leftover_tolerance_mm = 0.01;

void add_options(CLI::App& app, MachinableOptions& o)
{
    app.add_option("RELIEF", o.input, "relief height field, heights in mm (.exr .pfm .png)")
        ->required();
    app.add_option("--tool", o.tool,
                   "cutter: flat:D, ball:D, bull:D:r, vbit:D:ANGLE[:TIPD], "
                   "taper:TIPD:HALFANGLE[:SHANKD] (mm, degrees; shank default 6.35), or a name "
                   "from --tools")
        ->required();
    app.add_option("--tools", o.tools, "tool library (TOML, see examples/tools.toml)");
    o.grid.add_to(app);
    app.add_option("--depth", o.depth, "rescale the heights to this depth in mm (max - min)");
    app.add_option("--resample", o.resample,
                   "answer on a grid of this pixel size in mm (Catmull-Rom, clamped)");
    app.add_option("--cl", o.cl,
                   "write the CL surface (tool tip heights, mm, on every cell; an EXR keeps the "
                   "relief's mask in A) here (.exr .pfm)");
    app.add_option("--unreachable", o.unreachable,
                   "write a heat map of the material the tool cannot reach here (.png)");
    app.add_option("-o,--output", o.output,
                   "the opened relief: the surface the tool leaves (.exr .pfm); cells keep the "
                   "input's mask")
        ->required();
}

tool::ToolEntry resolve(const MachinableOptions& o)
{
    std::optional<tool::ToolLibrary> library;
    if (!o.tools.empty())
        library = tool::load_tool_library(o.tools);
    return tool::resolve_tool(o.tool, library ? &*library : nullptr, "--tool");
}

/// The opening of a rows x cols grid of pixel_mm cells must fit the memory
/// budget; --resample made it that big, or else the input itself.
void check_memory(const MachinableOptions& o, const MemoryBudget& budget,
                  const tool::Cutter& cutter, double rows, double cols, double pixel_mm)
{
    const double reach = std::ceil(0.5 * cutter.diameter() / pixel_mm);
    const std::string cells = cells_text(cols, rows);
    require_memory(budget, morph::estimated_machinable_bytes(rows, cols, reach),
                   o.resample ? "--resample" : o.input,
                   "opening a grid of " + number_text(pixel_mm) + " mm cells (" + cells + ")",
                   [&](double share) {
                       return "cells of " + coarser_pixel(pixel_mm, share) + " mm or larger fit";
                   });
}

HeightField load_input(const MachinableOptions& o, const MemoryBudget& budget,
                       const tool::Cutter& cutter)
{
    HeightField field = io::read_depth_image(o.input);
    o.grid.apply(field);
    if (!field.pixel_known())
        throw InputError("--pixel", o.input + " does not say its pixel size: give --pixel MM "
                                              "(one cell) or --size-mm W (the whole width)");
    if (o.depth)
        rescale_to_depth(field, *o.depth);
    if (o.resample) {
        // The size morph::resample makes, checked before it is made.
        const double pixel = require_positive(*o.resample, "--resample");
        check_memory(o, budget, cutter, std::max(1.0, std::round(field.height_mm() / pixel)),
                     std::max(1.0, std::round(field.width_mm() / pixel)), pixel);
        return morph::resample(field, pixel);
    }
    check_memory(o, budget, cutter, field.rows(), field.cols(), field.pixel());
    return field;
}

/// black (nothing left) -> red -> yellow -> white (the most left), on a
/// square-root scale so that thin leftovers show beside deep ones.
void write_heat_map(const std::string& path, const std::vector<float>& leftover, int rows, int cols,
                    double scale_mm)
{
    std::vector<std::uint8_t> rgb(leftover.size() * 3);
    for (std::size_t i = 0; i < leftover.size(); ++i) {
        const double t =
            scale_mm > 0.0 ? std::sqrt(std::clamp(leftover[i] / scale_mm, 0.0, 1.0)) : 0.0;
        for (int channel = 0; channel < 3; ++channel) {
            const double level = std::clamp(3.0 * t - channel, 0.0, 1.0);
            rgb[3 * i + channel] = static_cast<std::uint8_t>(level * 255.0 + 0.5);
        }
    }
    io::write_rgb_png(path, cols, rows, rgb);
}

int run_machinable(const MachinableOptions& o, const GlobalOptions& global)
{
    const auto start = std::chrono::steady_clock::now();
    check_output(o.output, {".exr", ".pfm"});
    if (!o.cl.empty())
        check_output(o.cl, {".exr", ".pfm"});
    if (!o.unreachable.empty())
        check_output(o.unreachable, {".png"});
    const tool::ToolEntry entry = resolve(o);
    const HeightField field = load_input(o, {global.max_memory_gb, global.quiet}, entry.cutter);

    morph::Machinable result = [&] {
        try {
            return morph::machinable(field, entry.cutter);
        } catch (const InputError& e) {
            if (e.source() != "tool")
                throw;
            throw InputError("--tool", e.location(), e.problem());
        }
    }();

    std::vector<float> leftover(field.size());
    double most = 0.0;
    std::size_t uncut = 0;
    for (std::size_t i = 0; i < leftover.size(); ++i) {
        leftover[i] = std::max(0.0f, result.opened.heights()[i] - field.heights()[i]);
        most = std::max(most, double(leftover[i]));
        uncut += leftover[i] > leftover_tolerance_mm ? 1 : 0;
    }
    io::write_height_field(o.output, result.opened);
    if (!o.cl.empty())
        io::write_surface(o.cl, result.cl); // defined on background cells too
    if (!o.unreachable.empty())
        write_heat_map(o.unreachable, leftover, field.rows(), field.cols(), most);

    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("machinable: %d x %d cells of %g mm, %s: %.2f %% of the cells keep more than "
                "%g mm the tool cannot reach, up to %.3f mm (%s)\n",
                field.rows(), field.cols(), field.pixel(), entry.cutter.describe().c_str(),
                100.0 * double(uncut) / double(leftover.size()), leftover_tolerance_mm, most,
                format_seconds(seconds).c_str());
    return 0;
}

} // namespace

Command add_machinable_command(CLI::App& parent, const GlobalOptions& global)
{
    auto options = std::make_shared<MachinableOptions>();
    CLI::App* app = parent.add_subcommand(
        "machinable", "open a relief by the cutter's shape: the surface the tool can cut");
    add_options(*app, *options);
    return Command{app, [options, &global] { return run_machinable(*options, global); }};
}

} // namespace basso::cli
