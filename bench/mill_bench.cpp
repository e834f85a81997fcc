// basso mill end to end (read EXR, plan, write G-code) on a synthetic relief,
// JSON lines on stdout. Default job: 640 x 820 cells, 80 mm wide, ball 3.175,
// stepover 0.5 mm, tolerance 0.01 mm, linuxcnc post. Case "taper-detail": the
// same relief, a detail pass with a tapered ball (taper:0.5:10, 6.35 mm shank)
// at stepover 0.12 mm on the machine grid basso mill chooses
// (toolpath::machine_grid, resampled as the CLI does; plan_s includes the
// resampling). `mill_bench big` adds 4000 x 4000 cells at 0.05 mm (only that,
// with progress on stderr; `big all`: both). `mill_bench taper [COLS]`: only
// the tapered case, on a COLS-wide relief of the same cell size (default 640).
// `mill_bench plaque RELIEF.exr`: the planning of examples/plaque.toml's three
// operations on that relief (e.g. `basso run`'s out/relief.exr at width_px 1600).
// `mill_bench rest [N]`: on an N x N relief (default 1000) the tapered detail
// pass over the whole relief, then as rest finishing after a ball 3.175
// (rest region from the ball's opening; rest_s is its share of plan_s), on the
// synthetic relief with fine ripples over one quarter.
// `--surface points|triangles` (anywhere on the line) sets the surface the
// finishing is exact for (MillJob::surface; default triangles, as basso
// mill); every JSON line says which.
#include "basso/gcode/post.hpp"
#include "basso/gcode/writer.hpp"
#include "basso/io/exr.hpp"
#include "basso/morph/resample.hpp"
#include "basso/tool/cutter.hpp"
#include "basso/toolpath/plan.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

using namespace basso;

namespace {

double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// `detail`: fine ripples (about 2 mm wavelength) over the north-east
/// quarter, where a 3.175 mm ball cannot reach and a detail tool can.
HeightField synthetic(int rows, int cols, double pixel, bool detail = false)
{
    HeightField f(rows, cols, pixel, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = (c + 0.5) / cols - 0.5, y = (r + 0.5) / rows - 0.5;
            const double d2 = x * x + y * y;
            f.at(r, c) = static_cast<float>(std::max(0.0, 3.0 * (1 - 4 * d2)) +
                                            0.4 * std::sin(40 * x) * std::cos(31 * y));
            if (detail && x > 0 && y < 0) // row 0 is north
                f.at(r, c) += static_cast<float>(0.15 * std::sin(400 * x) * std::cos(310 * y));
            f.at(r, c) = std::max(0.0f, f.at(r, c));
        }
    return f;
}

struct Case {
    tool::Cutter cutter = tool::Cutter::ball(3.175);
    double stepover_mm = 0.5;
    bool machine_grid = false;           ///< plan on toolpath::machine_grid (as basso mill does)
    std::vector<tool::Cutter> rest_from; ///< rest finishing after these tools
    bool detail = false;                 ///< synthetic(..., detail)
};

/// --surface: what every case plans on.
toolpath::Surface g_surface = toolpath::Surface::triangles;

const char* surface_name()
{
    return g_surface == toolpath::Surface::points ? "points" : "triangles";
}

/// The planning of examples/plaque.toml's three operations (roughing flat 3.175 at
/// 40 %, stepdown 1, allowance 0.2; ball 3.175 finishing at stepover 0.4, 0
/// and 90 deg) on a relief EXR (e.g. out/relief.exr of `basso run`), top at Z0.
void plaque(const std::string& exr)
{
    HeightField f = io::read_exr(exr);
    float top = -1e30f;
    for (float v : f.heights())
        top = std::max(top, std::isfinite(v) ? v : top);
    for (float& v : f.heights())
        v = std::isfinite(v) ? v - top : 0.0f;
    toolpath::MillJob job;
    job.finish_tool = tool::Cutter::ball(3.175);
    job.stepover_mm = 0.4;
    job.tolerance_mm = 0.01;
    job.stock_depth_mm = 8.0;
    job.surface = g_surface;
    for (int op = 0; op < 2; ++op) { // as basso run: roughing is planned with the first finishing
        toolpath::MillJob j = job;
        j.angle_deg = op == 1 ? 90.0 : 0.0;
        if (op == 0) {
            j.rough_tool = tool::Cutter::flat(3.175);
            j.rough_stepover_mm = 0.4 * 3.175;
            j.stepdown_mm = 1.0;
            j.allowance_mm = 0.2;
        }
        const double t0 = now();
        const std::clock_t cpu0 = std::clock();
        const toolpath::MillPlan plan = toolpath::plan_mill(f, j);
        const double wall = now() - t0;
        const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
        const toolpath::MillTimings& tm = plan.stats.timings;
        std::printf("{\"bench\":\"mill\",\"case\":\"plaque-op%d\",\"surface\":\"%s\","
                    "\"rows\":%d,\"cols\":%d,"
                    "\"plan_s\":%.4f,\"plan_cpu_s\":%.4f,\"roughing_s\":%.4f,\"passes_s\":%.4f,"
                    "\"fit_s\":%.4f,\"links_s\":%.4f,\"moves\":%zu}\n",
                    op + 1, surface_name(), f.rows(), f.cols(), wall, cpu, tm.roughing_s,
                    tm.passes_s, tm.fit_s, tm.links_s, plan.stats.moves);
    }
}

void run(const char* name, int rows, int cols, double pixel, bool show_progress,
         const Case& what = Case())
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    const auto exr = dir / "basso_mill_bench.exr";
    io::write_exr(exr, synthetic(rows, cols, pixel, what.detail));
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
    job.finish_tool = what.cutter;
    job.stepover_mm = what.stepover_mm;
    job.tolerance_mm = 0.01;
    job.surface = g_surface;
    job.rest.enabled = !what.rest_from.empty();
    job.rest.from = what.rest_from;
    int refine = 1;
    if (what.machine_grid) {
        const toolpath::MachineGrid g =
            toolpath::machine_grid(f.pixel(), f.rows(), f.cols(), job.stepover_mm);
        refine = g.refine;
        if (g.refine > 1)
            f = morph::resample(f, g.pixel_mm);
    }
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
        "{\"bench\":\"mill\",\"case\":\"%s\",\"surface\":\"%s\",\"rows\":%d,\"cols\":%d,"
        "\"pixel_mm\":%g,"
        "\"read_s\":%.4f,\"plan_s\":%.4f,\"plan_cpu_s\":%.4f,\"write_s\":%.4f,\"total_s\":%.4f,"
        "\"setup_s\":%.4f,\"passes_s\":%.4f,\"fit_s\":%.4f,\"links_s\":%.4f,"
        "\"estimate_s\":%.4f,\"rest_s\":%.4f,\"rest_cells\":%zu,\"refine\":%d,"
        "\"line_spacing_mm\":%g,\"moves\":%zu,\"bytes\":%zu,\"lines\":%zu}\n",
        name, surface_name(), rows, cols, pixel, t1 - t0, t2 - t1, plan_cpu, t3 - t2, t3 - t0,
        tm.setup_s, tm.passes_s, tm.fit_s, tm.links_s, tm.estimate_s, tm.rest_s,
        plan.stats.rest_cells, refine, plan.stats.line_spacing_mm, plan.stats.moves,
        files[0].text.size(), files[0].lines);
    std::filesystem::remove(exr);
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<char*> args{argv[0]};
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--surface" && i + 1 < argc) {
            const std::string s = argv[++i];
            if (s != "points" && s != "triangles") {
                std::fprintf(stderr, "mill_bench: --surface is points or triangles, not '%s'\n",
                             s.c_str());
                return 2;
            }
            g_surface = s == "points" ? toolpath::Surface::points : toolpath::Surface::triangles;
        } else {
            args.push_back(argv[i]);
        }
    }
    argc = static_cast<int>(args.size());
    argv = args.data();
    const std::string mode = argc > 1 ? argv[1] : "";
    Case taper;
    taper.cutter = tool::parse_cutter_spec("taper:0.5:10", "bench");
    taper.stepover_mm = 0.12;
    taper.machine_grid = true;
    if (mode == "plaque" && argc > 2) {
        plaque(argv[2]);
        return 0;
    }
    if (mode == "taper") {
        const int cols = argc > 2 ? std::stoi(argv[2]) : 640;
        const int rows = cols * 820 / 640;
        const std::string name =
            "taper-detail-" + std::to_string(cols) + "x" + std::to_string(rows);
        run(name.c_str(), rows, cols, 80.0 / 640, false, taper);
        return 0;
    }
    if (mode == "rest") {
        const int n = argc > 2 ? std::stoi(argv[2]) : 1000;
        const std::string size = std::to_string(n) + "x" + std::to_string(n);
        taper.detail = true;
        run(("taper-full-" + size).c_str(), n, n, 80.0 / 640, false, taper);
        taper.rest_from = {tool::Cutter::ball(3.175)};
        run(("taper-rest-" + size).c_str(), n, n, 80.0 / 640, false, taper);
        return 0;
    }
    const bool big = mode == "big";
    if (!big || argc > 2) {
        run("640x820", 820, 640, 80.0 / 640, false);
        run("taper-detail", 820, 640, 80.0 / 640, false, taper);
    }
    if (big)
        run("4000x4000", 4000, 4000, 0.05, true); // progress on stderr
    return 0;
}
