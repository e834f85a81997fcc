// carve_dome: the whole basso pipeline from C++, without the command line.
// A rippled dome (a depth map made here) becomes a 2 mm deep relief
// (relief::compress), a finishing toolpath for a 3 mm ball nose
// (toolpath::plan_mill), GRBL G-code (gcode::write_gcode), and that G-code
// is parsed back and simulated on a stock (sim::simulate).
//   carve_dome POSTPROCESSOR_DIR [OUT.nc]
#include "basso/core/error.hpp"
#include "basso/core/height_field.hpp"
#include "basso/gcode/parser.hpp"
#include "basso/gcode/post.hpp"
#include "basso/gcode/writer.hpp"
#include "basso/relief/compress.hpp"
#include "basso/sim/simulate.hpp"
#include "basso/toolpath/plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

// A dome with ripples on a 40 x 40 mm grid of 0.25 mm cells; the corners are background.
basso::HeightField rippled_dome()
{
    const int n = 160;
    basso::HeightField depth(n, n, 0.25);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = (c + 0.5) / n * 2 - 1, y = (r + 0.5) / n * 2 - 1;
            const double rr = x * x + y * y;
            depth.set_foreground(r, c, rr < 0.9);
            depth.at(r, c) = rr < 0.9 ? static_cast<float>(30 * std::sqrt(1 - rr) +
                                                           std::sin(12 * x) * std::cos(12 * y))
                                      : 0.0f;
        }
    return depth;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: carve_dome POSTPROCESSOR_DIR [OUT.nc]\n");
        return 2;
    }
    try {
        basso::relief::ReliefParams params;
        params.depth_mm = 2.0;
        basso::HeightField relief = basso::relief::compress(rippled_dome(), params);

        // Machine Z (ARCHITECTURE.md): the highest point at Z 0, the background at -depth.
        float top = 0.0f;
        for (int r = 0; r < relief.rows(); ++r)
            for (int c = 0; c < relief.cols(); ++c)
                top = std::max(top, relief.at(r, c));
        for (int r = 0; r < relief.rows(); ++r)
            for (int c = 0; c < relief.cols(); ++c)
                relief.at(r, c) = relief.foreground(r, c) ? relief.at(r, c) - top : -2.0f;

        basso::toolpath::MillJob job;
        job.name = "carve_dome";
        job.finish_tool = basso::tool::Cutter::ball(3.0);
        job.stepover_mm = 0.5;
        job.stock_depth_mm = 4.0;
        const basso::toolpath::MillPlan plan = basso::toolpath::plan_mill(relief, job);

        const basso::gcode::Post post = basso::gcode::load_post("grbl", {argv[1]});
        const std::string text = basso::gcode::write_gcode(plan.program, post).front().text;
        if (argc > 2)
            std::ofstream(argv[2]) << text;

        const basso::gcode::Program parsed = basso::gcode::parse_program(text, "carve_dome.nc");
        basso::sim::StockSpec stock;
        stock.width = relief.width_mm();
        stock.height = relief.height_mm();
        stock.thickness = 4.0;
        stock.pixel = 0.25;
        const basso::sim::SimResult cut = basso::sim::simulate(parsed, job.finish_tool, stock);
        std::printf("relief %dx%d cells, %zu G-code bytes, %zu motions, %.0f mm3 removed, "
                    "lowest Z %.3f mm\n",
                    relief.rows(), relief.cols(), text.size(), parsed.motions.size(),
                    cut.stats.removed_mm3, cut.stats.lowest_z);
        // The relief's lowest point is Z -2 (the background floor). The plan keeps 10 % of the
        // tolerance to the exact drop-cutter of the cell centres, and that drop-cutter dips
        // t(pixel / 2) = R - sqrt(R^2 - (pixel / 2)^2) between two centres of a flat floor
        // (5.2 um for this 3 mm ball on 0.25 mm cells), and GRBL's 3 decimals round by 0.5 um:
        // the floor pass runs at about -2.003 between centres and -1.9975 over them, in
        // scan-plane arcs (README, Limitations).
        const double rad = job.finish_tool.radius(), half = 0.5 * relief.pixel();
        const double dip = rad - std::sqrt(rad * rad - half * half);
        const double lowest_allowed = -2.0 - dip - 0.1 * job.tolerance_mm - 0.0005;
        return cut.stats.removed_mm3 > 0 && cut.stats.lowest_z >= lowest_allowed ? 0 : 1;
    } catch (const basso::Error& e) {
        std::fprintf(stderr, "carve_dome: %s\n", e.what());
        return 2;
    }
}
