// How far the drop-cutter on the triangulated height field (the surface
// relief.stl shows) lies above basso's exact drop-cutter on the cell centres:
// gap = CL_tri - CL_points, one JSON line per relief, cell size and cutter.
//   surface_gap_bench [--quick] [--queries N] [--pixel MM ...] [RELIEF.exr ...]
//   surface_gap_bench --mill RELIEF.exr [--pixel MM ...]
// --mill: plans the finishing raster `basso mill` would write (zigzag at 0
// deg, stepover 0.4 mm, tolerance 0.01 mm, no arcs) for each cutter, the
// relief's top at Z 0, and reports how far its feed moves (5 points per
// line, ends included) lie below the triangulated surface's drop-cutter.
// Each relief (heights in mm, pixel in the file) is resampled to 0.2, 0.1 and
// 0.05 mm cells (or each --pixel; morph::resample, as `--grid` does); a synthetic coin (a
// 2.5 mm rim, a sharp step to the floor, a 1.5 mm field inside) is drawn at
// each cell size. CL_tri is morph::brute_force_triangle_drop (exact to
// ~1e-9 mm), CL_points toolpath::DropCutter::at; queries at cell centres
// ("centre") and half a cell east of them ("mid", on X raster lines), every
// cell or an evenly spread subset (at most --queries, default 40000).
#include "basso/io/exr.hpp"
#include "basso/morph/brute_force.hpp"
#include "basso/morph/resample.hpp"
#include "basso/toolpath/drop_cutter.hpp"
#include "basso/toolpath/plan.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

namespace {

using basso::HeightField;
using basso::tool::Cutter;

HeightField coin(double pixel)
{
    const double width = 30.0;
    const int n = static_cast<int>(std::lround(width / pixel));
    HeightField f(n, n, pixel);
    f.set_pixel_known(true);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double d = std::hypot(f.x_of(c) - 15.0, f.y_of(r) - 15.0);
            const bool fg = d < 13.0;
            const double inside = 1.5 + 0.3 * std::sin(f.x_of(c)) * std::cos(0.7 * f.y_of(r));
            f.set_foreground(r, c, fg);
            f.at(r, c) = fg ? static_cast<float>(d > 11.5 ? 2.5 : inside) : 0.0f;
        }
    return f;
}

struct Stats {
    std::size_t n = 0;
    double max = 0.0, p99 = 0.0, p50 = 0.0, over_1um = 0.0;
};

Stats stats_of(std::vector<double> gaps)
{
    Stats s;
    s.n = gaps.size();
    if (gaps.empty())
        return s;
    std::sort(gaps.begin(), gaps.end());
    s.max = gaps.back();
    s.p99 = gaps[static_cast<std::size_t>(0.99 * double(gaps.size() - 1))];
    s.p50 = gaps[gaps.size() / 2];
    s.over_1um =
        double(std::count_if(gaps.begin(), gaps.end(), [](double g) { return g > 1e-3; })) /
        double(gaps.size());
    return s;
}

void measure(const std::string& name, const HeightField& f, const Cutter& cutter,
             std::size_t max_queries)
{
    const auto start = std::chrono::steady_clock::now();
    const basso::toolpath::DropCutter drop(f, cutter);
    const std::size_t cells = f.size();
    const std::size_t stride = std::max<std::size_t>(1, (cells + max_queries - 1) / max_queries);
    const std::size_t count = (cells + stride - 1) / stride;
    std::vector<double> centre(count), mid(count);
    const double px = f.pixel();
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = k * stride;
        const int r = static_cast<int>(i / f.cols()), c = static_cast<int>(i % f.cols());
        const double x = f.x_of(c), y = f.y_of(r);
        centre[k] = basso::morph::brute_force_triangle_drop(f, cutter, x, y).z - drop.at(x, y);
        const double xm = std::min(x + 0.5 * px, f.x_of(f.cols() - 1));
        mid[k] = basso::morph::brute_force_triangle_drop(f, cutter, xm, y).z - drop.at(xm, y);
    }
    const Stats a = stats_of(centre), b = stats_of(mid);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "{\"bench\":\"surface_gap\",\"relief\":\"%s\",\"rows\":%d,\"cols\":%d,"
        "\"pixel_mm\":%g,\"tool\":\"%s\",\"radius_px\":%.1f,\"queries\":%zu,"
        "\"centre\":{\"max_mm\":%.6f,\"p99_mm\":%.6f,\"p50_mm\":%.6f,\"share_over_0.001\":%.5f},"
        "\"mid\":{\"max_mm\":%.6f,\"p99_mm\":%.6f,\"p50_mm\":%.6f,\"share_over_0.001\":%.5f},"
        "\"seconds\":%.2f}\n",
        name.c_str(), f.rows(), f.cols(), px, cutter.spec().c_str(), cutter.radius() / px, a.n,
        a.max, a.p99, a.p50, a.over_1um, b.max, b.p99, b.p50, b.over_1um, seconds);
    std::fflush(stdout);
}

void measure_mill(const std::string& name, const HeightField& relief, const Cutter& cutter)
{
    const auto start = std::chrono::steady_clock::now();
    HeightField z = relief;
    const float top = *std::max_element(z.heights().begin(), z.heights().end());
    for (float& v : z.heights())
        v -= top;
    basso::toolpath::MillJob job;
    job.finish_tool = cutter;
    job.stepover_mm = 0.4;
    job.tolerance_mm = 0.01;
    job.arcs = false;
    const basso::toolpath::MillPlan plan = basso::toolpath::plan_mill(z, job);
    std::vector<std::array<double, 3>> points;
    for (const basso::toolpath::Operation& op : plan.program.operations) {
        basso::Vec3 at{0.0, 0.0, job.safe_z_mm};
        for (const basso::toolpath::Move& m : op.path.moves) {
            if (const auto* line = std::get_if<basso::toolpath::Line>(&m)) {
                for (int k = 0; k <= 4; ++k) {
                    const double u = k / 4.0;
                    points.push_back({at.x + u * (line->end.x - at.x),
                                      at.y + u * (line->end.y - at.y),
                                      at.z + u * (line->end.z - at.z)});
                }
            }
            if (const basso::Vec3* end = basso::toolpath::motion_end(m))
                at = *end;
        }
    }
    std::vector<double> below(points.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < points.size(); ++i)
        below[i] =
            basso::morph::brute_force_triangle_drop(z, cutter, points[i][0], points[i][1]).z -
            points[i][2];
    const Stats s = stats_of(below);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("{\"bench\":\"surface_gap_mill\",\"relief\":\"%s\",\"rows\":%d,\"cols\":%d,"
                "\"pixel_mm\":%g,\"tool\":\"%s\",\"tolerance_mm\":0.01,\"points\":%zu,"
                "\"below_tri_max_mm\":%.6f,\"below_tri_p99_mm\":%.6f,\"below_tri_p50_mm\":%.6f,"
                "\"share_below_0.001\":%.5f,\"seconds\":%.2f}\n",
                name.c_str(), z.rows(), z.cols(), z.pixel(), cutter.spec().c_str(), s.n, s.max,
                s.p99, s.p50, s.over_1um, seconds);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
    bool quick = false, mill = false;
    std::size_t max_queries = 40000;
    std::vector<std::string> reliefs;
    std::vector<double> pixels;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--quick")
            quick = true;
        else if (a == "--mill")
            mill = true;
        else if (a == "--pixel" && i + 1 < argc)
            pixels.push_back(std::stod(argv[++i]));
        else if (a == "--queries" && i + 1 < argc)
            max_queries = static_cast<std::size_t>(std::stoul(argv[++i]));
        else
            reliefs.push_back(a);
    }
    const double d = 3.175;
    const std::vector<Cutter> cutters = {Cutter::flat(d), Cutter::ball(d), Cutter::bull(d, 0.5),
                                         Cutter::vbit(d, 60.0), Cutter::tapered_ball(0.5, 10.0, d)};
    if (pixels.empty())
        pixels = quick ? std::vector<double>{0.2} : std::vector<double>{0.2, 0.1, 0.05};
    if (mill) {
        for (const std::string& path : reliefs) {
            const HeightField relief = basso::io::read_exr(path);
            for (double px : pixels) {
                const HeightField grid =
                    px == relief.pixel() ? relief : basso::morph::resample(relief, px);
                for (const Cutter& cutter : cutters)
                    measure_mill(path, grid, cutter);
            }
        }
        return 0;
    }
    for (double px : pixels) {
        const HeightField c = coin(px);
        for (const Cutter& cutter : cutters)
            measure("coin", c, cutter, max_queries);
        for (const std::string& path : reliefs) {
            const HeightField relief = basso::morph::resample(basso::io::read_exr(path), px);
            for (const Cutter& cutter : cutters)
                measure(path, relief, cutter, max_queries);
        }
    }
    return 0;
}
