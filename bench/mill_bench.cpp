// basso mill end to end (read EXR, plan, write G-code) on a synthetic relief,
// JSON lines on stdout. Default job: 640 x 820 cells, 80 mm wide, ball 3.175,
// stepover 0.5 mm, tolerance 0.01 mm, linuxcnc post. `mill_bench big` adds
// 4000 x 4000 cells at 0.05 mm (only that, with progress on stderr; `big all`: both).
#include "basso/gcode/post.hpp"
#include "basso/gcode/writer.hpp"
#include "basso/io/exr.hpp"
#include "basso/toolpath/plan.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>

using namespace basso;

namespace {

double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

HeightField synthetic(int rows, int cols, double pixel)
{
    HeightField f(rows, cols, pixel, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = (c + 0.5) / cols - 0.5, y = (r + 0.5) / rows - 0.5;
            const double d2 = x * x + y * y;
            f.at(r, c) = static_cast<float>(std::max(0.0, 3.0 * (1 - 4 * d2)) +
                                            0.4 * std::sin(40 * x) * std::cos(31 * y));
            f.at(r, c) = std::max(0.0f, f.at(r, c));
        }
    return f;
}

void run(const char* name, int rows, int cols, double pixel, bool show_progress)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    const auto exr = dir / "basso_mill_bench.exr";
    io::write_exr(exr, synthetic(rows, cols, pixel));
    const gcode::Post post = gcode::load_post("linuxcnc", {BASSO_SOURCE_POST_DIR});
    const double t0 = now();
    HeightField f = io::read_exr(exr);
    float top = 0;
    for (float v : f.heights())
        top = std::max(top, v);
    for (float& v : f.heights())
        v -= top;
    const double t1 = now();
    const std::clock_t cpu1 =
        std::clock(); // CPU of all threads: less sensitive to a loaded machine
    toolpath::MillJob job;
    job.finish_tool = tool::Cutter::ball(3.175);
    job.stepover_mm = 0.5;
    job.tolerance_mm = 0.01;
    const toolpath::MillPlan plan =
        toolpath::plan_mill(f, job, show_progress ? console_progress(false) : Progress());
    const double t2 = now();
    const double plan_cpu = static_cast<double>(std::clock() - cpu1) / CLOCKS_PER_SEC;
    const auto files = gcode::write_gcode(plan.program, post);
    std::FILE* out = std::fopen((dir / "basso_mill_bench.ngc").c_str(), "wb");
    std::fwrite(files[0].text.data(), 1, files[0].text.size(), out);
    std::fclose(out);
    const double t3 = now();
    const toolpath::MillTimings& tm = plan.stats.timings;
    std::printf(
        "{\"bench\":\"mill\",\"case\":\"%s\",\"rows\":%d,\"cols\":%d,\"pixel_mm\":%g,"
        "\"read_s\":%.4f,\"plan_s\":%.4f,\"plan_cpu_s\":%.4f,\"write_s\":%.4f,\"total_s\":%.4f,"
        "\"setup_s\":%.4f,\"passes_s\":%.4f,\"fit_s\":%.4f,\"links_s\":%.4f,"
        "\"estimate_s\":%.4f,\"line_spacing_mm\":%g,"
        "\"moves\":%zu,\"bytes\":%zu,\"lines\":%zu}\n",
        name, rows, cols, pixel, t1 - t0, t2 - t1, plan_cpu, t3 - t2, t3 - t0, tm.setup_s,
        tm.passes_s, tm.fit_s, tm.links_s, tm.estimate_s, plan.stats.line_spacing_mm,
        plan.stats.moves, files[0].text.size(), files[0].lines);
    std::filesystem::remove(exr);
}

} // namespace

int main(int argc, char** argv)
{
    const bool big = argc > 1 && std::string(argv[1]) == "big";
    if (!big || argc > 2)
        run("640x820", 820, 640, 80.0 / 640, false);
    if (big)
        run("4000x4000", 4000, 4000, 0.05, true); // progress on stderr
    return 0;
}
