// G-code emission speed: a raster-like finishing toolpath (mostly short G1
// moves with arcs at the row ends) through several posts. Prints JSON lines:
// {"bench":"emit","post":...,"moves":...,"threads":...,"pieces":...,"megabytes":...,
//  "seconds":...,"mb_per_s":...}: each post written in order on one thread
// ("pieces":0) and in pieces written ahead on OpenMP's threads.
// Usage: gcode_bench [MOVES] [POST_DIR]
#include "basso/gcode/post.hpp"
#include "basso/gcode/writer.hpp"
#include "basso/toolpath/toolpath.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

using namespace basso;
using namespace basso::toolpath;

namespace {

Program raster(int moves)
{
    Program program;
    program.name = "bench";
    program.tools = {{1, "ball:3", 3.0}};
    program.stock = {200, 200, 20};
    Operation op{"finishing", {}};
    Toolpath& p = op.path;
    p.moves.reserve(static_cast<std::size_t>(moves) + 16);
    p.tool(1).spindle(SpindleDirection::clockwise, 18000).rapid({0, 0, 5}).feed_rate(2000);
    const int per_row = 1000;
    const double step = 0.1993, stepover = 0.3;
    int row = 0;
    for (int i = 0; i < moves;) {
        const double y = row * stepover;
        for (int k = 0; k < per_row && i < moves; ++k, ++i) {
            const double x = row % 2 == 0 ? k * step : (per_row - 1 - k) * step;
            p.line({x, y, -2.0 + std::sin(x * 0.37) * std::cos(y * 0.21)});
        }
        const double x_end = row % 2 == 0 ? (per_row - 1) * step : 0.0;
        p.arc(Plane::xy, row % 2 == 0 ? ArcDirection::counterclockwise : ArcDirection::clockwise,
              {x_end, y + stepover / 2, 0}, {x_end, y + stepover, -2.0});
        ++row;
        ++i;
    }
    program.operations = {op};
    return program;
}

} // namespace

int main(int argc, char** argv)
{
    const int moves = argc > 1 ? std::atoi(argv[1]) : 2000000;
    // The shipped posts of the source tree (bench/CMakeLists.txt passes the
    // folder: __FILE__ may be relative, e.g. under ccache).
    const std::string dir = argc > 2 ? argv[2] : BASSO_SOURCE_POST_DIR;
    const Program program = raster(moves);
    for (const char* name : {"linuxcnc", "grbl", "fanuc", "marlin"})
        for (const std::size_t piece_moves : {std::size_t(0), gcode::WriteOptions{}.piece_moves}) {
            const gcode::Post post = gcode::load_post(name, {dir});
            double best = 1e300;
            std::size_t bytes = 0, pieces = 0;
            for (int repeat = 0; repeat < 3; ++repeat) {
                const auto start = std::chrono::steady_clock::now();
                const auto files =
                    gcode::write_gcode(program, post, {piece_moves, &pieces, nullptr});
                const double seconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                bytes = 0;
                for (const auto& f : files)
                    bytes += f.text.size();
                best = std::min(best, seconds);
            }
            const double mb = static_cast<double>(bytes) / 1e6;
            std::printf("{\"bench\":\"emit\",\"post\":\"%s\",\"moves\":%d,\"threads\":%d,"
                        "\"pieces\":%zu,\"megabytes\":%.3f,\"seconds\":%.4f,\"mb_per_s\":%.1f}\n",
                        name, moves, pieces > 0 ? omp_get_max_threads() : 1, pieces, mb, best,
                        mb / best);
        }
    return 0;
}
