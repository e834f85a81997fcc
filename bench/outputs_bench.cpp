// The costliest outputs of a job, one at a time, on a surface the size of the
// 1600-px plaque job's cut (1680 x 1500 cells of 0.05 mm, a dome with ripples
// and a background border): the shaded preview (render_shaded), its PNG, and
// the EXR of the heights. Each is the best of `repeat` runs on one thread (a
// job writes its files side by side, one per thread). One JSON line each:
//   {"bench":"outputs","case":"shade","rows":..,"cols":..,"best_s":..,"median_s":..}
//   outputs_bench [--repeat K] [COLS ROWS]
#include "basso/io/depth_image.hpp"
#include "basso/io/png.hpp"
#include "basso/io/preview.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

using namespace basso;

namespace {

HeightField surface_of(int rows, int cols)
{
    const double pixel = 0.05;
    HeightField f(rows, cols, pixel, 0.0f);
    const double cx = 0.5 * cols * pixel, cy = 0.5 * rows * pixel;
    const double radius = 0.45 * std::min(rows, cols) * pixel;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = f.x_of(c) - cx, y = f.y_of(r) - cy;
            const double d = std::sqrt(x * x + y * y);
            if (d > radius) {
                f.set_foreground(r, c, false);
                continue;
            }
            const double dome = 3.0 * (1.0 - (d / radius) * (d / radius));
            f.at(r, c) = static_cast<float>(dome + 0.1 * std::sin(3.0 * x) * std::cos(2.0 * y) - 3);
        }
    return f;
}

void report(const char* name, int rows, int cols, int repeat, const std::function<void()>& run)
{
    std::vector<double> times;
    for (int i = 0; i < repeat; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        run();
        times.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    std::printf("{\"bench\":\"outputs\",\"case\":\"%s\",\"rows\":%d,\"cols\":%d,\"best_s\":%.4f,"
                "\"median_s\":%.4f}\n",
                name, rows, cols, times.front(), times[times.size() / 2]);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
    int repeat = 5, cols = 1680, rows = 1500;
    std::vector<int> sizes;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--repeat" && i + 1 < argc)
            repeat = std::max(1, std::atoi(argv[++i]));
        else
            sizes.push_back(std::atoi(argv[i]));
    }
    if (sizes.size() == 2 && sizes[0] > 0 && sizes[1] > 0) {
        cols = sizes[0];
        rows = sizes[1];
    }
    const HeightField field = surface_of(rows, cols);
    const auto folder = std::filesystem::temp_directory_path() / "basso_outputs_bench";
    std::filesystem::create_directories(folder);
    io::Image image;
    report("shade", rows, cols, repeat, [&] { image = io::render_shaded(field); });
    report("png", rows, cols, repeat, [&] { io::write_image_png(folder / "shade.png", image); });
    report("exr", rows, cols, repeat,
           [&] { io::write_height_field(folder / "heights.exr", field); });
    std::filesystem::remove_all(folder);
    return 0;
}
