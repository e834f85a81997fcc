// Simulator benchmark: raster finishing programs swept with a ball nose, and
// fine-grid finishing rasters (a move every 0.05 mm cell, along X and along Y,
// a ball nose, a tapered ball, a flat and a bull nose) as a relief job at
// 0.05 mm writes them, and a tapered-ball detail pass at stepover 0.12 mm on
// 0.125 mm cells (detail_taper).
// Prints one JSON line per measurement on stdout:
//   {"bench":"sim","case":...,"moves":...,"cells":...,"parse_s":...,"sim_s":...,"whole_s":...}
// "whole_s" runs the `basso simulate` process (read program, parse, simulate,
// write the EXR and the report), as a user does.
#include "basso_process.hpp"

#include "basso/gcode/parser.hpp"
#include "basso/sim/simulate.hpp"
#include "basso/tool/cutter.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point start)
{
    return std::chrono::duration<double>(clock_type::now() - start).count();
}

// A zigzag raster along X (along Y if `along_y`) over a wavy relief 0..-3 mm:
// `rows` passes of `moves_per_row` G1 moves each.
std::string raster_program(double width, double height, int rows, int moves_per_row,
                           bool along_y = false)
{
    if (along_y)
        std::swap(width, height);
    std::string text = "G21 G90 G17\nG0 Z5\nS18000 M3\nF2000\n";
    text.reserve(static_cast<std::size_t>(rows) * moves_per_row * 32);
    char line[96];
    for (int r = 0; r < rows; ++r) {
        const double y = (r + 0.5) * height / rows;
        for (int i = 0; i <= moves_per_row; ++i) {
            const int k = r % 2 ? moves_per_row - i : i;
            const double x = k * width / moves_per_row;
            const double z = -1.5 - 1.5 * std::sin(x * 0.21) * std::cos(y * 0.17);
            const char* ax = along_y ? "Y" : "X";
            const char* ay = along_y ? "X" : "Y";
            if (r == 0 && i == 0) {
                std::snprintf(line, sizeof line, "G0 %s%.4f %s%.4f\nG1 Z%.4f\n", ax, x, ay, y, z);
            } else if (i == 0) {
                std::snprintf(line, sizeof line, "G1 %s%.4f Z%.4f\n", ay, y, z);
            } else {
                std::snprintf(line, sizeof line, "%s%.4f Z%.4f\n", ax, x, z);
            }
            text += line;
        }
    }
    text += "G0 Z5\nM5\nM30\n";
    return text;
}

void run_case(const char* name, double pixel, int cols, int rows, int passes, int moves_per_row,
              bool progress, const std::string& tool = "ball:3", bool along_y = false)
{
    const double width = cols * pixel, height = rows * pixel;
    const std::string text = raster_program(width, height, passes, moves_per_row, along_y);
    const auto dir = std::filesystem::temp_directory_path() / "basso_sim_bench";
    std::filesystem::create_directories(dir);
    const std::string program_path = (dir / (std::string(name) + ".nc")).string();
    std::ofstream(program_path) << text;

    auto start = clock_type::now();
    const basso::gcode::Program program = basso::gcode::parse_program(text, program_path);
    const double parse_s = seconds_since(start);
    basso::sim::StockSpec stock;
    stock.width = width;
    stock.height = height;
    stock.thickness = 10;
    stock.pixel = pixel;
    start = clock_type::now();
    const basso::sim::SimResult result =
        basso::sim::simulate(program, basso::tool::parse_cutter_spec(tool, "tool"), stock);
    const double sim_s = seconds_since(start);

    char stock_arg[64], pixel_arg[32];
    std::snprintf(stock_arg, sizeof stock_arg, "%.4fx%.4fx10", width, height);
    std::snprintf(pixel_arg, sizeof pixel_arg, "%.6f", pixel);
    const std::string out = (dir / (std::string(name) + ".exr")).string();
    const std::string report = (dir / (std::string(name) + ".json")).string();
    std::vector<std::string> args = {"simulate", program_path, "--tool",   tool,
                                     "--stock",  stock_arg,    "--pixel",  pixel_arg,
                                     "-o",       out,          "--report", report};
    if (!progress)
        args.push_back("--quiet");
    const bench::ProcessResult run = bench::run_basso(args, {}, progress);
    const double whole_s = run.wall_s;
    const int code = run.exit;
    std::printf("{\"bench\":\"sim\",\"case\":\"%s\",\"moves\":%zu,\"segments\":%zu,\"cols\":%d,"
                "\"rows\":%d,\"tool\":\"%s\",\"parse_s\":%.3f,\"sim_s\":%.3f,\"whole_s\":%.3f,"
                "\"exit\":%d}\n",
                name, program.motions.size(), result.stats.segments, result.cut.cols(),
                result.cut.rows(), tool.c_str(), parse_s, sim_s, whole_s, code);
    std::fflush(stdout);
}

// The same zigzag raster written out and as an O-word program (a while loop
// over rows calling a subroutine with a loop over moves): the interpreter's
// time per move for each (issue 15: loops within the same order as the moves
// written out), then both simulated on 80 x 70 mm at 0.125 mm with a ball
// nose 3: "cpu_s" is the CPU seconds of interpreting and simulating (both
// threads), the figure to compare on a shared machine.
void run_loops_case(int rows, int moves_per_row)
{
    const double width = 80.0, height = 70.0;
    const std::string plain = raster_program(width, height, rows, moves_per_row);
    char text[1024];
    std::snprintf(text, sizeof text,
                  "G21 G90 G17\nG0 Z5\nS18000 M3\nF2000\n"
                  "o<row> sub\n"
                  "  #<i> = 0\n"
                  "  o2 while [#<i> LE %d]\n"
                  "    #<k> = #<i>\n"
                  "    o3 if [#1 MOD 2]\n"
                  "      #<k> = [%d - #<i>]\n"
                  "    o3 endif\n"
                  "    #<x> = [#<k> * %.6f]\n"
                  "    G1 X#<x> Y#2 Z[-1.5 - 1.5 * SIN[#<x> * 0.21 * 57.29578] * COS[#2 * 0.17 * "
                  "57.29578]]\n"
                  "    #<i> = [#<i> + 1]\n"
                  "  o2 endwhile\n"
                  "o<row> endsub\n"
                  "G0 X0 Y%.6f\n"
                  "#<r> = 0\n"
                  "o1 while [#<r> LT %d]\n"
                  "  o<row> call [#<r>] [[#<r> + 0.5] * %.6f]\n"
                  "  #<r> = [#<r> + 1]\n"
                  "o1 endwhile\n"
                  "G0 Z5\nM5\nM30\n",
                  moves_per_row, moves_per_row, width / moves_per_row, 0.5 * height / rows, rows,
                  height / rows);
    basso::sim::StockSpec stock;
    stock.width = width;
    stock.height = height;
    stock.thickness = 10;
    stock.pixel = 0.125;
    const basso::tool::Cutter cutter = basso::tool::parse_cutter_spec("ball:3", "tool");
    for (const auto& [name, program] :
         {std::pair{"plain", plain}, std::pair{"loops", std::string(text)}}) {
        const auto start = clock_type::now();
        const std::clock_t cpu = std::clock();
        const basso::gcode::Program p = basso::gcode::parse_program(program, "bench.nc");
        const double seconds = seconds_since(start);
        const double parse_cpu = double(std::clock() - cpu) / CLOCKS_PER_SEC;
        // Simulated too: the time a user waits for either way of writing it.
        const auto sim_start = clock_type::now();
        const basso::sim::SimResult result = basso::sim::simulate(p, cutter, stock);
        const double sim_s = seconds_since(sim_start);
        const double cpu_s = double(std::clock() - cpu) / CLOCKS_PER_SEC;
        std::printf("{\"bench\":\"sim\",\"case\":\"interpret_%s\",\"moves\":%zu,"
                    "\"bytes\":%zu,\"parse_s\":%.3f,\"parse_cpu_s\":%.3f,\"us_per_move\":%.3f,"
                    "\"sim_s\":%.3f,\"segments\":%zu,\"cpu_s\":%.3f}\n",
                    name, p.motions.size(), program.size(), seconds, parse_cpu,
                    1e6 * seconds / static_cast<double>(p.motions.size()), sim_s,
                    result.stats.segments, cpu_s);
        std::fflush(stdout);
    }
}

} // namespace

int main(int argc, char** argv)
{
    const std::string_view arg = argc > 1 ? argv[1] : "";
    const bool big = arg != "--small";
    run_loops_case(big ? 1000 : 200, big ? 1000 : 500);
    if (arg == "--loops")
        return 0; // only the 1 M-move loops against the same moves written out
    run_case("raster_50k", 0.125, 640, 436, 218, 229, false);
    if (big)
        run_case("raster_1M", 0.125, 2000, 2000, 1000, 1000, true);
    // 40 x 35 mm at 0.05 mm, stepover 0.4 mm, a move every cell.
    run_case("fine_x", 0.05, 800, 700, 87, 800, false, "ball:3.175");
    run_case("fine_y", 0.05, 800, 700, 100, 700, false, "ball:3.175", true);
    if (big) {
        run_case("fine_x_taper", 0.05, 800, 700, 87, 800, false, "taper:0.5:5:3.175");
        // The same raster with the flat-bottomed shapes (each its own row kernel).
        run_case("fine_x_flat", 0.05, 800, 700, 87, 800, false, "flat:3.175");
        run_case("fine_x_bull", 0.05, 800, 700, 87, 800, false, "bull:3.175:0.5");
    }
    // Issue 13's detail pass: 80 x 70.25 mm at 0.125 mm, stepover 0.12 mm, a
    // move every cell, a tapered ball on a 6.35 mm shank (the cone reaches the
    // 0..-3 mm relief with a fraction of the shank's disc).
    run_case("detail_taper", 0.125, 640, 562, 585, 640, false, "taper:0.5:10");
    return 0;
}
