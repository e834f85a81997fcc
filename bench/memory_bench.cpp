// Memory estimates against measured peaks: `basso relief` of the medallion
// mesh at three widths (each method) and `basso simulate` of a raster program
// at three cell sizes, each run as its own process. One JSON line per run:
//   {"bench":"memory","step":"relief","case":"gradient 2000 px","cells":...,
//    "estimate_mb":...,"peak_mb":...,"ratio":...}
// ratio = estimate / measured peak; the estimates are meant to be within
// +-30 % (README, "Limits").
#include "basso_process.hpp"

#include "basso/relief/compress.hpp"
#include "basso/sim/stock.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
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
    const std::string program = (dir / "raster.nc").string();
    std::ofstream(program) << raster_program(84, 75);
    for (double pixel : {0.1, 0.05, 0.025}) {
        basso::sim::StockSpec stock{84, 75, 8, pixel};
        const double peak =
            peak_mb({"-q", "simulate", program, "--tool", "ball:3.175", "--stock", "84x75x8",
                     "--pixel", std::to_string(pixel), "-o", (dir / "c.exr").string()});
        print("simulate", std::to_string(pixel) + " mm", double(stock.cols()) * stock.rows(),
              basso::sim::estimated_simulation_bytes(stock, false), peak);
    }
    return 0;
}
