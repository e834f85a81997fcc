#include "basso/toolpath/raster.hpp"

#include "basso/core/error.hpp"
#include "basso/toolpath/grid_line.hpp"
#include "basso/toolpath/rest.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace basso::toolpath {

namespace {

PassPlane plane_of(double ux, double uy)
{
    if (std::fabs(uy) < 1e-12)
        return PassPlane::vertical_xz;
    if (std::fabs(ux) < 1e-12)
        return PassPlane::vertical_yz;
    return PassPlane::other;
}

/// Reports the fraction of `done` lines out of `total` from thread 0 only
/// (the callback need not be thread-safe).
void report(const RasterParams& p, int done, int total)
{
    if (!p.progress.silent() && omp_get_thread_num() == 0 && total > 0)
        p.progress.update("mill: raster lines", static_cast<double>(done) / total);
}

struct Frame {
    double ux = 1, uy = 0, nx = 0, ny = 1;
    double t_min = 0, t_max = 0, n_min = 0, n_max = 0;
};

Frame frame_of(const Boundary& boundary, double angle_deg)
{
    const double a = angle_deg * std::numbers::pi / 180.0;
    Frame f;
    f.ux = std::cos(a);
    f.uy = std::sin(a);
    // Snap axis directions so X / Y rasters are exactly in their planes.
    if (std::fabs(f.ux) < 1e-12)
        f.ux = 0;
    if (std::fabs(f.uy) < 1e-12)
        f.uy = 0;
    f.nx = -f.uy;
    f.ny = f.ux;
    f.t_min = f.n_min = 1e300;
    f.t_max = f.n_max = -1e300;
    for (double cx : {0.0, boundary.width()})
        for (double cy : {0.0, boundary.height()}) {
            f.t_min = std::min(f.t_min, cx * f.ux + cy * f.uy);
            f.t_max = std::max(f.t_max, cx * f.ux + cy * f.uy);
            f.n_min = std::min(f.n_min, cx * f.nx + cy * f.ny);
            f.n_max = std::max(f.n_max, cx * f.nx + cy * f.ny);
        }
    return f;
}

bool reversed_line(const RasterParams& p, int k)
{
    return p.pattern == RasterPattern::oneway ? p.climb : (k % 2) == 1;
}

/// The spans of one line (origin o, direction u) in cutting order, each as
/// its start and end parameter.
std::vector<std::pair<double, double>> cut_spans(const Boundary& boundary, const Frame& f,
                                                 double ox, double oy, bool reverse,
                                                 const RestRegion* region)
{
    auto spans = boundary.clip(ox, oy, f.ux, f.uy, f.t_min - 1e-9, f.t_max + 1e-9);
    if (region) { // from the first to the last region cell: one profile, clipped after
        std::vector<std::pair<double, double>> hulls;
        for (const auto& [b0, b1] : spans) {
            const auto inside = region->clip(ox, oy, f.ux, f.uy, b0, b1);
            if (!inside.empty())
                hulls.emplace_back(inside.front().first, inside.back().second);
        }
        spans = std::move(hulls);
    }
    if (reverse) {
        std::reverse(spans.begin(), spans.end());
        for (auto& s : spans)
            std::swap(s.first, s.second);
    }
    return spans;
}

/// The lines' passes in order; with a region, their pieces in it. Profiling
/// each region span on its own costs more than profiling across the gaps
/// once (every profile call scans the footprint at both ends).
std::vector<Pass> flatten(std::vector<std::vector<Pass>>& per_line, const RestRegion* region)
{
    std::vector<Pass> out;
    for (auto& line : per_line)
        for (auto& pass : region ? clip_passes(line, *region) : line)
            out.push_back(std::move(pass));
    return out;
}

/// One raster at `angle_deg`, lines evenly spread over the extent.
std::vector<Pass> one_raster(const DropCutter& drop, const Boundary& boundary,
                             const RasterParams& p, double angle_deg)
{
    const Frame f = frame_of(boundary, angle_deg);
    const double span = f.n_max - f.n_min;
    const int lines = std::max(1, static_cast<int>(std::ceil(span / p.stepover_mm - 1e-9)) + 1);
    const double spacing = lines > 1 ? span / (lines - 1) : 0.0;
    std::vector<std::vector<Pass>> per_line(static_cast<std::size_t>(lines));
    const PassPlane plane = plane_of(f.ux, f.uy);
#pragma omp parallel for schedule(dynamic, 4)
    for (int k = 0; k < lines; ++k) {
        const double off = lines > 1 ? f.n_min + k * spacing : 0.5 * (f.n_min + f.n_max);
        const double ox = off * f.nx, oy = off * f.ny;
        for (auto [t0, t1] : cut_spans(boundary, f, ox, oy, reversed_line(p, k), p.region)) {
            Pass pass;
            pass.plane = plane;
            pass.points = drop_profile(drop, ox + t0 * f.ux, oy + t0 * f.uy, ox + t1 * f.ux,
                                       oy + t1 * f.uy, p.profile);
            per_line[static_cast<std::size_t>(k)].push_back(std::move(pass));
        }
        report(p, k, lines);
    }
    return flatten(per_line, p.region);
}

/// The fixed coordinates of an axis raster's lines in normal order: every
/// k-th row / column of cell centres from the first edge one, plus the last
/// edge one (k = grid_line_cells); k = 0: lines evenly spread from the first
/// to the last edge row / column, at most the stepover apart.
std::vector<double> grid_line_coords(const GridRaster& grid, bool flip, double stepover_mm)
{
    const int count = grid.lines();
    auto coord = [&](int normal) { return grid.line_coord(flip ? count - 1 - normal : normal); };
    std::vector<double> out;
    const int k = grid_line_cells(grid.drop().relief().pixel(), stepover_mm);
    if (k > 0) {
        for (int m = 0; m < count; m += k)
            out.push_back(coord(m));
        if ((count - 1) % k != 0)
            out.push_back(coord(count - 1));
        return out;
    }
    const double first = coord(0), last = coord(count - 1);
    const double span = std::fabs(last - first);
    const int lines = std::max(1, static_cast<int>(std::ceil(span / stepover_mm - 1e-9)) + 1);
    out.push_back(first);
    for (int m = 1; m + 1 < lines; ++m)
        out.push_back(first + (last - first) * m / (lines - 1));
    if (lines > 1)
        out.push_back(last);
    return out;
}

/// One raster at an axis angle (quarter = 0..3 for 0, 90, 180, 270 deg),
/// lines on cell-centre rows or columns, or between them.
std::vector<Pass> grid_raster(const DropCutter& drop, const Boundary& boundary,
                              const RasterParams& p, int quarter)
{
    const Frame f = frame_of(boundary, 90.0 * quarter);
    const GridAxis axis = quarter % 2 == 0 ? GridAxis::x : GridAxis::y;
    const GridRaster grid(drop, axis);
    // Normal order m to line index: the normal is +Y (0 deg), -X (90), -Y
    // (180), +X (270); rows count from the north, columns from the west.
    const bool flip = quarter == 0 || quarter == 1;
    const std::vector<double> coords = grid_line_coords(grid, flip, p.stepover_mm);
    const int lines = static_cast<int>(coords.size());
    std::vector<std::vector<Pass>> per_line(coords.size());
    const PassPlane plane = plane_of(f.ux, f.uy);
#pragma omp parallel for schedule(dynamic, 2)
    for (int m = 0; m < lines; ++m) {
        const double c = coords[static_cast<std::size_t>(m)];
        const double ox = axis == GridAxis::x ? 0.0 : c, oy = axis == GridAxis::x ? c : 0.0;
        const double u = axis == GridAxis::x ? f.ux : f.uy; // along coordinate = t * u
        for (auto [t0, t1] : cut_spans(boundary, f, ox, oy, reversed_line(p, m), p.region)) {
            Pass pass;
            pass.plane = plane;
            pass.points = grid.profile_at(c, t0 * u, t1 * u, p.profile);
            per_line[static_cast<std::size_t>(m)].push_back(std::move(pass));
        }
        report(p, m, lines);
    }
    return flatten(per_line, p.region);
}

/// 0..3 when angle_deg is a multiple of 90 deg, else -1.
int axis_quarter(double angle_deg)
{
    const double q = angle_deg / 90.0;
    const double r = std::round(q);
    if (std::fabs(q - r) > 1e-12)
        return -1;
    return static_cast<int>(((static_cast<long long>(r) % 4) + 4) % 4);
}

std::vector<Pass> any_raster(const DropCutter& drop, const Boundary& boundary,
                             const RasterParams& p, double angle_deg)
{
    const int quarter = axis_quarter(angle_deg);
    if (p.on_grid && quarter >= 0)
        return grid_raster(drop, boundary, p, quarter);
    return one_raster(drop, boundary, p, angle_deg);
}

} // namespace

int grid_line_cells(double pixel_mm, double stepover_mm)
{
    const int k = static_cast<int>(std::floor(stepover_mm / pixel_mm + 1e-9));
    return k >= 1 && k * pixel_mm >= (1.0 - max_grid_line_loss) * stepover_mm ? k : 0;
}

double raster_line_spacing(const HeightField& relief, const Boundary& boundary,
                           const RasterParams& params)
{
    const int quarter = axis_quarter(params.angle_deg);
    if (params.on_grid && quarter >= 0) {
        const double px = relief.pixel();
        const int k = grid_line_cells(px, params.stepover_mm);
        if (k > 0)
            return k * px;
        const int count = quarter % 2 == 0 ? relief.rows() : relief.cols();
        const double span = (count - 1) * px;
        const int lines =
            std::max(1, static_cast<int>(std::ceil(span / params.stepover_mm - 1e-9)) + 1);
        return lines > 1 ? span / (lines - 1) : 0.0;
    }
    const Frame f = frame_of(boundary, params.angle_deg);
    const double span = f.n_max - f.n_min;
    const int lines =
        std::max(1, static_cast<int>(std::ceil(span / params.stepover_mm - 1e-9)) + 1);
    return lines > 1 ? span / (lines - 1) : 0.0;
}

std::vector<Pass> raster_passes(const DropCutter& drop, const Boundary& boundary,
                                const RasterParams& params)
{
    if (!(params.stepover_mm > 0) || !std::isfinite(params.stepover_mm))
        throw InputError("stepover", "must be a length > 0");
    std::vector<Pass> out = any_raster(drop, boundary, params, params.angle_deg);
    if (params.pattern == RasterPattern::cross) {
        std::vector<Pass> second = any_raster(drop, boundary, params, params.angle_deg + 90.0);
        for (auto& pass : second)
            out.push_back(std::move(pass));
    }
    return out;
}

} // namespace basso::toolpath
