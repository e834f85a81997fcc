// Cost of planning on the triangulated surface: a finishing grid raster
// (toolpath::raster_passes on rows, tolerance 0.01 mm, mill's profile
// bounds and 1 um rim margin) on the cell-centre
// points and on the triangles (DropCutter Surface::triangles), same relief
// and cutter. One JSON line per case:
//   {"bench":"triangle_paths","cutter":"ball:3.175","cells":...,"points_s":...,
//    "triangles_s":...,"ratio":...}
//   triangle_paths_bench [--pixel MM] [COLS [CUTTER...]]   (default 300: COLS x 0.8 COLS
//   cells of 0.2 mm; cutters ball:3.175 flat:3.175 taper:0.5:10)
#include "basso/toolpath/plan.hpp"
#include "basso/toolpath/raster.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// Smooth bumps, a ridge and a step (machine Z <= 0).
HeightField relief_of(int cols, double pixel)
{
    const int rows = cols * 4 / 5;
    HeightField f(rows, cols, pixel, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = f.x_of(c), y = f.y_of(r), w = f.width_mm(), h = f.height_mm();
            double z =
                2.0 * std::exp(-((x - 0.3 * w) * (x - 0.3 * w) + (y - 0.5 * h) * (y - 0.5 * h)) /
                               (0.02 * w * w));
            z += 1.5 * std::max(0.0, 1.0 - std::fabs(x - 0.7 * w) / (0.08 * w));
            if (y < 0.25 * h && x > 0.5 * w) // a step
                z += 1.0;
            f.at(r, c) = static_cast<float>(z - 5.0);
        }
    return f;
}

double plan_seconds(const HeightField& relief, const tool::Cutter& cutter, Surface surface,
                    std::size_t& points_out)
{
    // As mill's finishing: the post's 1 um rim margin, points riding 10 % of
    // the tolerance higher than the profile's own 3 % below.
    const DropCutter drop(relief, cutter, 0.001, surface);
    RasterParams r;
    r.stepover_mm = 0.4;
    r.on_grid = true;
    r.profile = profile_params(0.01, relief.pixel());
    r.profile.below_mm += 0.1 * 0.01;
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Pass> passes = raster_passes(drop, Boundary(relief, {}), r);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    points_out = 0;
    for (const Pass& p : passes)
        points_out += p.points.size();
    return passes.empty() ? -1.0 : s;
}

} // namespace

int main(int argc, char** argv)
{
    double pixel = 0.2;
    if (argc > 2 && std::string(argv[1]) == "--pixel") {
        pixel = std::atof(argv[2]);
        argc -= 2;
        argv += 2;
    }
    const int cols = argc > 1 ? std::atoi(argv[1]) : 300;
    const HeightField relief = relief_of(cols, pixel);
    std::vector<std::string> specs = {"ball:3.175", "flat:3.175", "taper:0.5:10"};
    if (argc > 2)
        specs.assign(argv + 2, argv + argc);
    for (const std::string& spec : specs) {
        const tool::Cutter cutter = tool::parse_cutter_spec(spec, "bench");
        std::size_t np = 0, nt = 0;
        const double points = plan_seconds(relief, cutter, Surface::points, np);
        const double triangles = plan_seconds(relief, cutter, Surface::triangles, nt);
        std::printf("{\"bench\":\"triangle_paths\",\"cutter\":\"%s\",\"pixel\":%g,\"cells\":%zu,"
                    "\"points_s\":%.4f,\"triangles_s\":%.4f,\"ratio\":%.2f,"
                    "\"points_samples\":%zu,\"triangles_samples\":%zu}\n",
                    spec.c_str(), pixel, relief.size(), points, triangles, triangles / points, np,
                    nt);
        std::fflush(stdout);
    }
    return 0;
}
