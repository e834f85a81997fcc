// Benchmark of the CL surface and the opening (ARCHITECTURE.md "Performance
// is a feature"): one JSON line per measurement on stdout.
//   morph_bench [--quick | --headline]
// --headline: only the 10 mm ball's CL surface, opening and machinable.
// The envelope code is the best SIMD target of this CPU, or the one the
// environment variable BASSO_SIMD names (scalar, sse4, avx2, avx512, neon,
// best); each line gives it as "simd".
// The relief is a synthetic 1000 x 1000 field at 0.1 mm (smooth hills,
// sharp steps and a little noise), the tool a 10 mm ball (R = 50 cells).
#include "basso/morph/brute_force.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/morph/resample.hpp"
#include "basso/morph/testing.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <random>
#include <string>

namespace {

using basso::HeightField;
using basso::tool::Cutter;

/// A relief-like field: smooth hills (3 mm), 2 mm walls, and a fine texture
/// (0.8 mm wavelength) finer than the tool. `noise_mm` adds per-cell noise
/// (a rough surface: the hardest case, few cells the tool touches).
HeightField relief(int rows, int cols, double pixel, float noise_mm)
{
    HeightField field(rows, cols, pixel);
    std::mt19937 random(42);
    std::uniform_real_distribution<float> noise(0.0f, noise_mm);
    const double two_pi = 6.283185307179586;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = c * pixel;
            const double y = r * pixel;
            double h = 3.0 * std::sin(0.21 * x) * std::cos(0.17 * y) + 3.0;
            h += (std::fmod(x + y, 25.0) < 8.0) ? 2.0 : 0.0; // steep walls
            h += 0.02 * std::sin(two_pi * x / 0.8) * std::sin(two_pi * y / 0.8);
            field.at(r, c) = static_cast<float>(h) + noise(random);
        }
    return field;
}

double cpu_now()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double g_cpu_seconds = 0.0; // CPU time of the last measurement, all threads

/// Wall-clock seconds of f(); the CPU seconds go to g_cpu_seconds (on a
/// shared, loaded machine the wall time overstates the cost, CPU time not).
template <class F> double seconds(F&& f)
{
    const double cpu_start = cpu_now();
    const auto start = std::chrono::steady_clock::now();
    f();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    g_cpu_seconds = cpu_now() - cpu_start;
    return wall;
}

void report(const char* bench, const Cutter& cutter, const HeightField& field, double radius_px,
            double s)
{
    std::printf("{\"bench\":\"%s\",\"cutter\":\"%s\",\"rows\":%d,\"cols\":%d,\"radius_px\":%g,"
                "\"threads\":%d,\"simd\":\"%s\",\"seconds\":%.4f,\"cpu_seconds\":%.4f}\n",
                bench, cutter.spec().c_str(), field.rows(), field.cols(), radius_px,
                omp_get_max_threads(), basso::morph::testing::envelope_code().c_str(), s,
                g_cpu_seconds);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    const bool headline = argc > 1 && std::strcmp(argv[1], "--headline") == 0;
    const double pixel = 0.1;
    const HeightField field = relief(1000, 1000, pixel, 0.0f);
    const Cutter ball = Cutter::ball(10.0);
    namespace morph = basso::morph;

    // The headline: CL surface and opening together, 10 mm ball, R = 50 cells.
    report("cl_surface", ball, field, 50, seconds([&] { morph::cl_surface(field, ball); }));
    report("opening", ball, field, 50, seconds([&] { morph::opening(field, ball); }));
    report("machinable", ball, field, 50, seconds([&] { morph::machinable(field, ball); }));
    if (headline)
        return 0;
    const HeightField rough = relief(1000, 1000, pixel, 0.05f);
    report("machinable_rough", ball, rough, 50, seconds([&] { morph::machinable(rough, ball); }));
    for (const Cutter& other : {Cutter::flat(10.0), Cutter::bull(10.0, 2.0),
                                Cutter::vbit(10.0, 60.0), Cutter::tapered_ball(1.0, 10.0, 10.0)})
        report("machinable", other, field, 50, seconds([&] { morph::machinable(field, other); }));

    // Brute force, O(pixels x R^2), on a 250 x 250 crop (1/16 of the pixels).
    HeightField small(250, 250, pixel);
    for (int r = 0; r < 250; ++r)
        for (int c = 0; c < 250; ++c)
            small.at(r, c) = field.at(r, c);
    report("cl_surface_brute_force", ball, small, 50,
           seconds([&] { morph::brute_force_cl_surface(small, ball); }));
    report("cl_surface", ball, small, 50, seconds([&] { morph::cl_surface(small, ball); }));

    // Growth with R: about linear.
    for (int radius_px : {5, 10, 20, 40, 60, 80, 100}) {
        if (quick && radius_px > 40)
            break;
        const Cutter sweep = Cutter::ball(2.0 * radius_px * pixel);
        report("cl_surface", sweep, field, radius_px,
               seconds([&] { morph::cl_surface(field, sweep); }));
        report("machinable", sweep, field, radius_px,
               seconds([&] { morph::machinable(field, sweep); }));
    }
    report("resample", ball, field, 0, seconds([&] { morph::resample(field, 0.07); }));
    return 0;
}
