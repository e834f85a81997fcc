#include "basso/sim/deviation.hpp"

#include "basso/core/error.hpp"
#include "basso/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace basso::sim {

HeightField place_target(const HeightField& relief, double depth_mm)
{
    require_positive(depth_mm, "depth");
    if (relief.empty())
        throw InputError("target", "the target relief is empty");
    const HeightField::Range range = relief.foreground_range();
    HeightField placed(relief.rows(), relief.cols(), relief.pixel(), static_cast<float>(-depth_mm));
    placed.set_pixel_known(relief.pixel_known());
    const double span = range.span();
    for (int r = 0; r < relief.rows(); ++r)
        for (int c = 0; c < relief.cols(); ++c) {
            if (!relief.foreground(r, c))
                continue;
            const double unit = span > 0 ? (relief.at(r, c) - range.max) / span : 0.0;
            placed.at(r, c) = static_cast<float>(unit * depth_mm);
        }
    return placed;
}

namespace {

// Index of the simulated cell nearest to the target cell centre, -1 if outside.
long long nearest_cell(const HeightField& cut, const HeightField& target, int r, int c)
{
    const double x = target.x_of(c), y = target.y_of(r);
    const int col = static_cast<int>(std::floor(x / cut.pixel()));
    const int row = cut.rows() - 1 - static_cast<int>(std::floor(y / cut.pixel()));
    if (col < 0 || row < 0 || col >= cut.cols() || row >= cut.rows())
        return -1;
    return static_cast<long long>(cut.index(row, col));
}

} // namespace

Deviation compare_with_target(const SimResult& result, const gcode::Program& program,
                              const HeightField& target, double tolerance_mm)
{
    Deviation d;
    d.tolerance = std::max(0.0, tolerance_mm);
    d.gouge = HeightField(target.rows(), target.cols(), target.pixel(), 0.0f);
    d.gouge.set_pixel_known(target.pixel_known());
    d.leftover = d.gouge;
    d.cells = target.size();
    // Rows on every thread (a job compares after each operation, 2 M cells
    // at 0.05 mm); the sums per row, added in row order, so that the figures
    // do not depend on the threads.
    const int rows = target.rows();
    std::vector<double> row_left(static_cast<std::size_t>(rows)),
        row_sq(static_cast<std::size_t>(rows));
    double max_left = 0.0, max_gouge = 0.0;
    std::size_t leftover_cells = 0, gouged_cells = 0;
    std::map<int, GougeLine> by_line;
#pragma omp parallel reduction(max : max_left, max_gouge) reduction(+ : leftover_cells, gouged_cells)
    {
        std::map<int, GougeLine> mine;
#pragma omp for schedule(static)
        for (int r = 0; r < rows; ++r) {
            double sum_left = 0.0, sum_sq = 0.0;
            for (int c = 0; c < target.cols(); ++c) {
                const long long i = nearest_cell(result.cut, target, r, c);
                const double cut = i < 0 ? 0.0 : result.cut.heights()[static_cast<std::size_t>(i)];
                const double diff = cut - target.at(r, c);
                sum_sq += diff * diff;
                if (diff > 0) {
                    d.leftover.at(r, c) = static_cast<float>(diff);
                    sum_left += diff;
                    max_left = std::max(max_left, diff);
                    leftover_cells += diff > d.tolerance;
                    continue;
                }
                d.gouge.at(r, c) = static_cast<float>(-diff);
                max_gouge = std::max(max_gouge, -diff);
                if (-diff <= d.tolerance)
                    continue;
                ++gouged_cells;
                const int motion = i < 0 ? -1 : result.owner[static_cast<std::size_t>(i)];
                if (motion < 0)
                    continue;
                const int line = program.motions[static_cast<std::size_t>(motion)].line;
                GougeLine& g = mine[line];
                g.line = line;
                g.depth = std::max(g.depth, -diff);
                ++g.cells;
            }
            row_left[static_cast<std::size_t>(r)] = sum_left;
            row_sq[static_cast<std::size_t>(r)] = sum_sq;
        }
#pragma omp critical(basso_gouge_lines)
        for (const auto& [line, g] : mine) { // the deepest and the count: any order
            GougeLine& all = by_line[line];
            all.line = line;
            all.depth = std::max(all.depth, g.depth);
            all.cells += g.cells;
        }
    }
    d.max_leftover = max_left;
    d.max_gouge = max_gouge;
    d.leftover_cells = leftover_cells;
    d.gouged_cells = gouged_cells;
    if (d.cells > 0) {
        double sum_left = 0.0, sum_sq = 0.0;
        for (int r = 0; r < rows; ++r) {
            sum_left += row_left[static_cast<std::size_t>(r)];
            sum_sq += row_sq[static_cast<std::size_t>(r)];
        }
        d.mean_leftover = sum_left / static_cast<double>(d.cells);
        d.rms = std::sqrt(sum_sq / static_cast<double>(d.cells));
    }
    for (const auto& entry : by_line)
        d.lines.push_back(entry.second);
    std::sort(d.lines.begin(), d.lines.end(),
              [](const GougeLine& a, const GougeLine& b) { return a.depth > b.depth; });
    return d;
}

std::vector<std::uint8_t> heat_map_rgb(const Deviation& d, double scale_mm)
{
    const double scale = scale_mm > 0 ? scale_mm : std::max({d.max_gouge, d.max_leftover, 1e-9});
    std::vector<std::uint8_t> rgb(d.gouge.size() * 3, 255);
    for (std::size_t i = 0; i < d.gouge.size(); ++i) {
        const double gouge = d.gouge.heights()[i], left = d.leftover.heights()[i];
        const double amount = std::max(gouge, left);
        if (amount <= d.tolerance)
            continue;
        // Fade from white to full colour; at least a clear tint once off target.
        const double f = std::clamp(0.25 + 0.75 * amount / scale, 0.0, 1.0);
        const auto fade = static_cast<std::uint8_t>(std::lround(255 * (1 - f)));
        std::uint8_t* p = &rgb[i * 3];
        if (gouge > left) {
            p[1] = fade;
            p[2] = fade;
        } else {
            p[0] = fade;
            p[1] = fade;
        }
    }
    return rgb;
}

} // namespace basso::sim
