// Memory estimates against measured peaks, each run as its own process:
// `basso relief` of the medallion mesh at three widths (each method),
// `basso machinable` and `basso mill --grid` of that relief at three grids,
// and `basso simulate` of a raster program at three cell sizes, alone and
// against a target relief. One JSON line per run:
//   {"bench":"memory","step":"relief","case":"gradient 2000 px","cells":...,
//    "estimate_mb":...,"peak_mb":...,"ratio":...}
// ratio = estimate / measured peak; the estimates are meant to be within
// +-30 % (README, "Limits").
#include "basso_process.hpp"

#include "basso/morph/cl_surface.hpp"
#include "basso/relief/compress.hpp"
#include "basso/sim/stock.hpp"
#include "basso/tool/cutter.hpp"
#include "basso/toolpath/plan.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

/// Peak RSS (MB) of `basso ARGS...`; -1 if it failed.
double peak_mb(const std::vector<std::string>& args)
{
    const bench::ProcessResult r = bench::run_basso(args);
    return r.exit == 0 ? r.peak_rss_mb : -1.0;
}

void print(const char* step, const std::string& name, double cells, double estimate_bytes,
           double peak)
{
    const double estimate = estimate_bytes / (1024.0 * 1024.0);
    std::printf("{\"bench\":\"memory\",\"step\":\"%s\",\"case\":\"%s\",\"cells\":%.0f,"
                "\"estimate_mb\":%.0f,\"peak_mb\":%.0f,\"ratio\":%.2f}\n",
                step, name.c_str(), cells, estimate, peak, peak > 0 ? estimate / peak : 0.0);
    std::fflush(stdout);
}

// A zigzag raster over the whole stock, 1 mm apart, 0.5 mm moves.
std::string raster_program(double width, double height)
{
    std::string text = "G21 G90 G17\nG0 Z5\nS18000 M3\nF2000\nG0 X0 Y0.5\nG1 Z-1\n";
    char line[64];
    for (double y = 0.5; y < height; y += 1.0) {
        std::snprintf(line, sizeof line, "G1 Y%.3f\n", y);
        text += line;
        for (double x = 0.0; x <= width; x += 0.5) {
            std::snprintf(line, sizeof line, "X%.3f Z%.3f\n", x,
                          -1.0 - 0.5 * ((int(x) + int(y)) % 2));
            text += line;
        }
    }
    return text + "G0 Z5\nM30\n";
}

} // namespace

int main()
{
    const fs::path dir = fs::temp_directory_path() / "basso_memory_bench";
    fs::create_directories(dir);
    const std::string mesh = std::string(BASSO_SOURCE_EXAMPLES_DIR) + "/models/medallion.stl";
    const double aspect = 1403.0 / 1600.0; // the medallion seen from +z
    for (const char* method : {"gradient", "linear"})
        for (int width : {1000, 2000, 4000}) {
            const double cells = width * std::ceil(width * aspect);
            const double peak = peak_mb({"-q", "relief", mesh, "--method", method, "--width-px",
                                         std::to_string(width), "-o", (dir / "r.exr").string()});
            print("relief", std::string(method) + " " + std::to_string(width) + " px", cells,
                  basso::relief::estimated_peak_bytes(cells, basso::relief::parse_method(method)),
                  peak);
        }
    // The 1000 px relief (0.0772 mm cells) opened and planned on three grids.
    const std::string relief = (dir / "r.exr").string();
    peak_mb({"-q", "relief", mesh, "--width-px", "1000", "-o", relief});
    const double width_mm = 77.16, height_mm = 67.67; // the medallion at 1000 px
    for (double grid : {0.08, 0.04, 0.02}) {
        const double rows = std::round(height_mm / grid), cols = std::round(width_mm / grid);
        const std::string name = std::to_string(grid).substr(0, 4) + " mm";
        const double reach = std::ceil(1.5875 / grid);
        print("machinable", name, rows * cols,
              basso::morph::estimated_machinable_bytes(rows, cols, reach),
              peak_mb({"-q", "machinable", relief, "--tool", "ball:3.175", "--resample",
                       std::to_string(grid), "-o", (dir / "m.exr").string()}));
        print("mill", name, rows * cols, basso::toolpath::estimated_planning_bytes(rows * cols),
              peak_mb({"-q", "mill", relief, "--post", "linuxcnc", "--tool", "ball:3.175",
                       "--depth", "3", "--stepover", "0.5", "--grid", std::to_string(grid), "-o",
                       (dir / "m.ngc").string()}));
    }
    // The same relief finished at three stepovers (the raster's points), and
    // with every other tool shape at two.
    const std::vector<std::pair<const char*, std::vector<double>>> finishes = {
        {"ball:3.175", {0.1, 0.05, 0.02}},
        {"bull:3.175:0.5", {0.1, 0.05}},
        {"taper:0.5:10", {0.1, 0.05}},
        {"flat:3.175", {0.1, 0.05}},
        {"vbit:6:60", {0.1, 0.05}}};
    for (const auto& [spec, stepovers] : finishes)
        for (double stepover : stepovers) {
            basso::toolpath::MillJob job;
            job.finish_tool = basso::tool::parse_cutter_spec(spec, "bench");
            job.stepover_mm = stepover;
            print(
                "mill",
                std::string(spec) + " stepover " + std::to_string(stepover).substr(0, 4) + " mm",
                877000, basso::toolpath::estimated_planning_bytes(877, 1000, 0.07716, job),
                peak_mb({"-q", "mill", relief, "--post", "linuxcnc", "--tool", spec, "--depth", "3",
                         "--stepover", std::to_string(stepover), "-o", (dir / "m.ngc").string()}));
        }
    const std::string program = (dir / "raster.nc").string();
    std::ofstream(program) << raster_program(84, 75);
    // A target of 0.1 mm cells over the whole stock.
    const std::string target = (dir / "t.exr").string();
    peak_mb({"-q", "relief", mesh, "--size-mm", "84", "--width-px", "840", "-o", target});
    const double target_cells = 840.0 * 737.0;
    for (double pixel : {0.1, 0.05, 0.025}) {
        basso::sim::StockSpec stock{84, 75, 8, pixel};
        const double cells = double(stock.cols()) * stock.rows();
        const std::vector<std::string> args = {"-q",
                                               "simulate",
                                               program,
                                               "--tool",
                                               "ball:3.175",
                                               "--stock",
                                               "84x75x8",
                                               "--pixel",
                                               std::to_string(pixel),
                                               "-o",
                                               (dir / "c.exr").string()};
        print("simulate", std::to_string(pixel).substr(0, 5) + " mm", cells,
              basso::sim::estimated_simulation_bytes(stock, 0.0), peak_mb(args));
        std::vector<std::string> with_target = args;
        for (const char* a : {"--target", target.c_str(), "--depth", "3"})
            with_target.push_back(a);
        print("simulate", std::to_string(pixel).substr(0, 5) + " mm, target", cells,
              basso::sim::estimated_simulation_bytes(stock, target_cells), peak_mb(with_target));
    }
    return 0;
}
