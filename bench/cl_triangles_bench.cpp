// Time of morph::cl_surface_triangles (exact drop-cutter on the triangulated
// height field) vs morph::cl_surface (point samples), one JSON line each:
//   cl_triangles_bench [--size N] [RELIEF.exr ...]
// A synthetic N x N relief (default 1000, 0.1 mm cells: waves, a raised disk
// with a sharp 2 mm step, background corners) with ball and flat cutters of
// R = 16 and 50 cells; then for each RELIEF.exr (heights in mm) resampled to
// 0.2 mm, the same two timings and the largest gap CL_tri - CL_points for
// ball 3.175 and flat 3.175.
#include "basso/io/exr.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/morph/cl_triangles.hpp"
#include "basso/morph/resample.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using basso::HeightField;
using basso::tool::Cutter;

HeightField synthetic(int n, double pixel)
{
    HeightField f(n, n, pixel);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = c * pixel, y = r * pixel, cx = n * pixel / 2.0;
            double h = 1.0 + 0.5 * std::sin(x * 0.7) * std::cos(y * 0.5);
            if (std::hypot(x - cx, y - cx) < n * pixel / 4.0)
                h += 2.0;
            const bool background = r + c < n / 10;
            f.set_foreground(r, c, !background);
            f.at(r, c) = background ? 0.0f : static_cast<float>(h);
        }
    return f;
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void measure(const std::string& relief, const HeightField& f, const Cutter& cutter)
{
    auto t0 = std::chrono::steady_clock::now();
    const HeightField points = basso::morph::cl_surface(f, cutter);
    const double t_points = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const HeightField tri = basso::morph::cl_surface_triangles(f, cutter);
    const double t_tri = seconds_since(t0);
    double gap = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double d = double(tri.heights()[i]) - points.heights()[i];
        gap = std::max(gap, d);
        sum += d;
    }
    std::printf("{\"bench\":\"cl_triangles\",\"relief\":\"%s\",\"rows\":%d,\"cols\":%d,"
                "\"pixel_mm\":%g,\"tool\":\"%s\",\"radius_px\":%.1f,\"threads\":%d,"
                "\"cl_surface_s\":%.3f,\"cl_surface_triangles_s\":%.3f,"
                "\"max_gap_mm\":%.6f,\"mean_gap_mm\":%.6f}\n",
                relief.c_str(), f.rows(), f.cols(), f.pixel(), cutter.spec().c_str(),
                cutter.radius() / f.pixel(), omp_get_max_threads(), t_points, t_tri, gap,
                sum / static_cast<double>(f.size()));
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
    int n = 1000;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--size" && i + 1 < argc)
            n = std::stoi(argv[++i]);
        else
            files.push_back(a);
    }
    const double px = 0.1;
    const HeightField f = synthetic(n, px);
    for (double r_px : {16.0, 50.0})
        for (const Cutter& cutter : {Cutter::ball(2.0 * r_px * px), Cutter::flat(2.0 * r_px * px)})
            measure("synthetic", f, cutter);
    for (const std::string& path : files) {
        const HeightField relief = basso::morph::resample(basso::io::read_exr(path), 0.2);
        for (const Cutter& cutter : {Cutter::ball(3.175), Cutter::flat(3.175)})
            measure(path, relief, cutter);
    }
}
