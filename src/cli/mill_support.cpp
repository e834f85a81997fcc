#include "mill_support.hpp"

#include "common.hpp"

#include "basso/gcode/parser.hpp"
#include "basso/gcode/writer.hpp"
#include "basso/io/preview.hpp"
#include "basso/morph/resample.hpp"
#include "basso/sim/time_estimate.hpp"
#include "basso/toolpath/plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>

namespace basso::cli {

double estimate_seconds(const toolpath::Program& program, const gcode::Post& post)
{
    double seconds = 0.0;
    for (const gcode::GcodeFile& file : gcode::write_gcode(program, post))
        seconds += sim::estimate_time(gcode::parse_program(file.text, program.name), post.machine)
                       .accelerated_s;
    return seconds;
}

void require_planning_memory(const MemoryBudget& budget, int rows, int cols, double pixel_mm,
                             const toolpath::MillJob& job, const std::string& setting)
{
    require_memory(
        budget, toolpath::estimated_planning_bytes(rows, cols, pixel_mm, job), setting,
        "planning lines " + number_text(job.stepover_mm) + " mm apart on " + cells_text(cols, rows),
        [&](double share) {
            return "a stepover of " + number_text(job.stepover_mm / share) + " mm or more fits";
        });
}

HeightField place_relief(const HeightField& relief, bool die)
{
    HeightField out = relief;
    const int rows = relief.rows(), cols = relief.cols();
    const std::uint8_t* mask = relief.mask().data();
    const float* heights = relief.heights().data();
    const auto n = static_cast<std::ptrdiff_t>(relief.size());
    float top = 0.0f;
    // Both loops on all threads (at 1600 px, 2.2 M cells, about 20 ms on one);
    // the maximum is the same in any order.
#pragma omp parallel for schedule(static) reduction(max : top)
    for (std::ptrdiff_t i = 0; i < n; ++i)
        if (mask[i] && std::isfinite(heights[i]))
            top = std::max(top, heights[i]);
#pragma omp parallel for schedule(static)
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int src = die ? cols - 1 - c : c;
            float h = relief.foreground(r, src) ? relief.at(r, src) : 0.0f;
            if (!std::isfinite(h))
                h = 0.0f;
            out.at(r, c) = die ? -h : h - top;
            out.set_foreground(r, c, relief.foreground(r, src));
        }
    return out;
}

HeightField to_machine_grid(const HeightField& relief, double stepover_mm, bool raster,
                            double angle_deg, bool quiet)
{
    const double quarter = angle_deg / 90.0;
    if (!raster || std::fabs(quarter - std::round(quarter)) > 1e-12)
        return relief;
    const toolpath::MachineGrid g =
        toolpath::machine_grid(relief.pixel(), relief.rows(), relief.cols(), stepover_mm);
    if (!quiet) {
        if (!g.lines_on_grid)
            std::fprintf(stderr,
                         "mill: machine grid %.6g mm (the relief's), raster lines between cell "
                         "rows at most %.6g mm apart (stepover)\n",
                         g.pixel_mm, stepover_mm);
        else
            std::fprintf(stderr,
                         "mill: machine grid %.6g mm (the relief's / %d), raster lines %.6g mm "
                         "apart (%d cells; stepover %.6g mm)\n",
                         g.pixel_mm, g.refine, g.spacing_mm, g.line_cells, stepover_mm);
    }
    return g.refine == 1 ? relief : morph::resample(relief, g.pixel_mm);
}

namespace {

void plot_line(io::Image& img, double x0, double y0, double x1, double y1,
               const std::array<std::uint8_t, 3>& colour)
{
    const int n =
        std::max(1, static_cast<int>(std::ceil(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0)))));
    for (int k = 0; k <= n; ++k) {
        const double t = static_cast<double>(k) / n;
        const int x = static_cast<int>(std::floor(x0 + t * (x1 - x0)));
        const int y = static_cast<int>(std::floor(y0 + t * (y1 - y0)));
        if (x < 0 || y < 0 || x >= img.width || y >= img.height)
            continue;
        std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
        for (int ch = 0; ch < 3; ++ch)
            p[ch] = static_cast<std::uint8_t>((p[ch] + 2 * colour[ch]) / 3);
    }
}

} // namespace

void write_toolpath_png(const std::string& path, const HeightField& relief_z,
                        const toolpath::Program& program)
{
    using namespace toolpath;
    io::Image img = io::render_shaded(relief_z, relief_preview_options(relief_z));
    const double px = relief_z.pixel();
    const int rows = relief_z.rows();
    auto ix = [&](const Vec3& p) { return p.x / px; };
    auto iy = [&](const Vec3& p) { return rows - p.y / px; };
    Vec3 at{0, 0, 0};
    bool known = false;
    for (const Operation& op : program.operations)
        for (const Move& m : op.path.moves) {
            const Vec3* moved_to = motion_end(m);
            if (!moved_to)
                continue;
            const Vec3 end = *moved_to;
            const bool rapid = std::holds_alternative<Rapid>(m);
            if (known && (end.x != at.x || end.y != at.y))
                plot_line(img, ix(at), iy(at), ix(end), iy(end),
                          rapid ? std::array<std::uint8_t, 3>{220, 30, 30}
                                : std::array<std::uint8_t, 3>{20, 60, 200});
            at = end;
            known = true;
        }
    io::write_image_png(path, img);
}

} // namespace basso::cli
