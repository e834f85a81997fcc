// relief_bench: times relief::compress on synthetic depth maps, one JSON line each.
//   relief_bench [--repeat N] [--method M] [SIZE ...]
//     default sizes 1000 4096; all three methods (or only M); each run N times
//     (default 1), the fastest reported. Stage fields (prepare_s, filter_s,
//     setup_s, solve_s, finish_s) are wall-clock seconds of that run.
// Threads: OMP_NUM_THREADS (the README figures use 2). peak_rss_mb is the
// process' peak resident set during the run (input field included), measured
// by resetting VmHWM through /proc/self/clear_refs; bytes_per_pixel is that
// peak minus the resident set before the input was made, per pixel.
#include "basso/relief/compress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include <omp.h>
#include <sys/resource.h>

namespace {

long status_kb(const char* key)
{
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(key, 0) == 0)
            return std::atol(line.c_str() + std::string(key).size());
    return 0;
}

// CPU seconds of all threads (spin-waiting included): with one thread, a load-robust measure.
double cpu_seconds()
{
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

long minor_faults()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt;
}

void reset_peak()
{
    std::ofstream("/proc/self/clear_refs") << "5";
}

// A blobby shape (about half the grid) with a dome, ripples, a step and bumps.
basso::HeightField synthetic(int n)
{
    basso::HeightField f(n, n, 100.0 / n, 0.0f);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = (c + 0.5) / n * 2 - 1, y = (r + 0.5) / n * 2 - 1;
            const double a = std::atan2(y, x), rad = std::hypot(x, y);
            const double edge = 0.78 + 0.12 * std::sin(5 * a) + 0.05 * std::cos(9 * a);
            if (rad >= edge) {
                f.set_foreground(r, c, false);
                continue;
            }
            const double t = 1 - (rad / edge) * (rad / edge);
            double h = 300 * std::sqrt(t) + 4 * std::sin(40 * x) * std::sin(37 * y);
            h += (x > 0.1 ? 60 : 0) + 20 * std::exp(-((x + 0.4) * (x + 0.4) + y * y) * 80);
            f.at(r, c) = static_cast<float>(h);
        }
    return f;
}

void run(int n, basso::relief::Method method, int repeat, long baseline_kb)
{
    const basso::HeightField input = synthetic(n);
    reset_peak();
    basso::relief::ReliefParams params;
    params.method = method;
    basso::relief::ReliefStats stats;
    double seconds = 0.0;
    long peak_kb = 0;
    double cpu = 0.0; // the least process CPU time of the runs
    long faults = 0;  // page faults of the last run (fresh pages touched)
    for (int i = 0; i < repeat; ++i) {
        basso::relief::ReliefStats s;
        const long f0 = minor_faults();
        const double c0 = cpu_seconds();
        const auto t0 = std::chrono::steady_clock::now();
        const basso::HeightField out = basso::relief::compress(input, params, {}, &s);
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double c = cpu_seconds() - c0;
        faults = minor_faults() - f0;
        if (i == 0) // later runs reuse the allocator's pages: the first one is the real peak
            peak_kb = status_kb("VmHWM:");
        if (i == 0 || t < seconds)
            seconds = t, stats = s;
        cpu = i == 0 ? c : std::min(cpu, c);
    }
    const double pixels = double(n) * n;
    std::printf("{\"bench\":\"relief\",\"method\":\"%s\",\"rows\":%d,\"cols\":%d,"
                "\"fg_fraction\":%.3f,\"threads\":%d,\"seconds\":%.4f,"
                "\"solver_iterations\":%d,\"solver_residual\":%.2e,\"achieved_ratio\":%.6f,"
                "\"peak_rss_mb\":%.1f,\"bytes_per_pixel\":%.1f,\"prepare_s\":%.4f,"
                "\"filter_s\":%.4f,\"setup_s\":%.4f,\"solve_s\":%.4f,\"finish_s\":%.4f,\"cpu_s\":%."
                "4f,\"page_faults\":%ld}\n",
                basso::relief::method_name(method), n, n,
                static_cast<double>(input.foreground_count()) / pixels, omp_get_max_threads(),
                seconds, stats.solver_iterations, stats.solver_residual, stats.achieved_ratio,
                static_cast<double>(peak_kb) / 1024.0,
                static_cast<double>(peak_kb - baseline_kb) * 1024.0 / pixels, stats.seconds_prepare,
                stats.seconds_filter, stats.seconds_setup, stats.seconds_solve,
                stats.seconds_finish, cpu, faults);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<int> sizes;
    std::vector<basso::relief::Method> methods = {basso::relief::Method::gradient,
                                                  basso::relief::Method::laplacian,
                                                  basso::relief::Method::linear};
    int repeat = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--repeat" && i + 1 < argc)
            repeat = std::max(1, std::atoi(argv[++i]));
        else if (arg == "--method" && i + 1 < argc)
            methods = {basso::relief::parse_method(argv[++i])};
        else
            sizes.push_back(std::atoi(argv[i]));
    }
    if (sizes.empty())
        sizes = {1000, 4096};
    const long baseline_kb = status_kb("VmRSS:");
    for (int n : sizes)
        for (auto m : methods)
            run(n, m, repeat, baseline_kb);
    return 0;
}
