// tool_aware_bench: how much of a relief's fine detail the ideal cut of a
// tool keeps (its opening), for the ordinary relief and the tool-aware one
// (design::tool_aware_relief).
//   tool_aware_bench [--width-px N] [--tool SPEC] [--fine-boost K] [--detail-scale S] MESH...
// Each mesh is rasterized from +z at N px across 80 mm (default 640),
// compressed to 4 mm deep, and opened by the tool (default ball:3.175).
// One JSON line per mesh and relief: the detail measure (issue 16) of the
// relief and of its opening against the source, the seconds the relief took
// (the tool-aware one includes its own ordinary relief), and the fraction of
// the foreground where the opening stands more than 0.01 mm above the relief.
#include "basso/design/tool_aware.hpp"
#include "basso/io/mesh.hpp"
#include "basso/io/rasterize.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/relief/compress.hpp"
#include "basso/relief/detail.hpp"
#include "basso/tool/cutter.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

using namespace basso;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double cpu_seconds()
{
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

void report(const std::string& mesh, const char* relief_name, const HeightField& relief,
            const HeightField& source, const tool::Cutter& cutter, double relief_s, double cpu_s)
{
    const HeightField cut = morph::opening(relief, cutter);
    const relief::DetailMeasure v = relief::measure_detail(relief, source);
    const relief::DetailMeasure c = relief::measure_detail(cut, source);
    long fg = 0, off = 0;
    for (std::size_t k = 0; k < relief.size(); ++k)
        if (relief.mask()[k]) {
            ++fg;
            off += cut.heights()[k] - relief.heights()[k] > 0.01f;
        }
    std::printf("{\"bench\":\"tool_aware\",\"mesh\":\"%s\",\"relief\":\"%s\",\"tool\":\"%s\","
                "\"cols\":%d,\"rows\":%d,\"relief_s\":%.3f,\"cpu_s\":%.3f,\"virtual_gain\":%.4f,"
                "\"virtual_fidelity\":%.4f,\"cut_gain\":%.4f,\"cut_fidelity\":%.4f,"
                "\"unmachinable_fraction\":%.4f,\"depth_mm\":%.4f}\n",
                mesh.c_str(), relief_name, cutter.spec().c_str(), relief.cols(), relief.rows(),
                relief_s, cpu_s, v.shade_gain, v.shade_fidelity, c.shade_gain, c.shade_fidelity,
                fg ? double(off) / double(fg) : 0.0, double(relief.foreground_range().span()));
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
    int width_px = 640;
    std::string tool_spec = "ball:3.175";
    design::ToolAwareOptions options;
    std::vector<std::string> meshes;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--width-px" && i + 1 < argc)
            width_px = std::atoi(argv[++i]);
        else if (a == "--tool" && i + 1 < argc)
            tool_spec = argv[++i];
        else if (a == "--fine-boost" && i + 1 < argc)
            options.fine_boost = std::atof(argv[++i]);
        else if (a == "--detail-scale" && i + 1 < argc)
            options.detail_scale = std::atof(argv[++i]);
        else
            meshes.push_back(a);
    }
    const tool::Cutter cutter = tool::parse_cutter_spec(tool_spec, "--tool");
    for (const std::string& mesh : meshes) {
        io::RasterOptions raster;
        raster.width_px = width_px;
        raster.margin_px = 4;
        HeightField source = io::rasterize(io::read_mesh(mesh), raster);
        source.set_pixel(80.0 / width_px);
        relief::ReliefParams params;
        params.depth_mm = 4.0;
        auto t = std::chrono::steady_clock::now();
        double cpu = cpu_seconds();
        const HeightField ordinary = relief::compress(source, params);
        report(mesh, "ordinary", ordinary, source, cutter, seconds_since(t), cpu_seconds() - cpu);
        t = std::chrono::steady_clock::now();
        cpu = cpu_seconds();
        design::ToolAwareStats stats;
        const HeightField aware =
            design::tool_aware_relief(source, params, cutter, options, {}, &stats);
        report(mesh, "tool_aware", aware, source, cutter, seconds_since(t), cpu_seconds() - cpu);
    }
}
