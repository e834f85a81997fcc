// Scallop height as the finishing input, measured (issue 14): `basso mill
// --scallop H` and uniform rasters, each simulated (`basso simulate` on the
// relief's own grid), scallop = simulated cut - the tool's opening (`basso
// machinable`: what the tool can leave), over the cells inside the boundary
// (the whole stock less a tool radius along its edges). Prints one JSON line
// per program (p99 and max of the scallop, path length, estimated time) and
// the ratio of the uniform raster whose p99 first reaches the scallop's to
// the scallop program's path.
//
//   scallop_bench RELIEF.exr [--size-mm 80] [--depth 4] [--tool ball:3.175]
//                 [--scallop 0.01] [--tolerance 0.01] [--dir DIR]
//
// The relief of the issue: basso relief armadillo.off --method gradient
// --depth 4 --width-px 400 --view +z -o arma.exr (CGAL's armadillo.off).
#include "basso_process.hpp"

#include "basso/io/exr.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace basso;

namespace {

struct Args {
    std::string relief, tool = "ball:3.175", dir = "scallop_bench_out";
    double size_mm = 80, depth = 4, scallop = 0.01, tolerance = 0.01;
};

struct Result {
    double p99 = 0, max = 0, mean_offset = 0, cut_m = 0, minutes = 0;
};

std::string text(double v)
{
    std::ostringstream o;
    o << v;
    return o.str();
}

/// "cut 1.234 m" and "est. 12.3 min" of mill's summary line.
void read_summary(const fs::path& out, Result& r)
{
    std::ifstream in(out);
    const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::smatch m;
    if (std::regex_search(s, m, std::regex("cut ([0-9.]+) m")))
        r.cut_m = std::stod(m[1]);
    if (std::regex_search(s, m, std::regex("est\\. ([0-9.]+) min")))
        r.minutes = std::stod(m[1]);
}

int run(const std::vector<std::string>& args, const fs::path& stdout_file = {})
{
    if (stdout_file.empty())
        return bench::run_basso(args).exit;
    // The summary is wanted: through a shell redirect of the same command.
    std::string cmd = std::string("'") + BASSO_EXE + "'";
    for (const std::string& a : args)
        cmd += " '" + a + "'";
    cmd += " > '" + stdout_file.string() + "' 2>/dev/null";
    return std::system(cmd.c_str());
}

/// Scallop statistics of `cut` against `opened` (same grid), inside the boundary.
Result compare(const HeightField& cut, const HeightField& opened, double margin_mm)
{
    Result r;
    std::vector<double> d;
    const int edge = static_cast<int>(std::ceil(margin_mm / opened.pixel()));
    for (int row = edge; row < opened.rows() - edge; ++row)
        for (int c = edge; c < opened.cols() - edge; ++c)
            if (opened.foreground(row, c)) // machinable writes the floor on background cells
                d.push_back(double(cut.at(row, c)) - double(opened.at(row, c)));
    if (d.empty())
        return r;
    double sum = 0;
    for (double v : d)
        sum += v;
    r.mean_offset = sum / double(d.size());
    std::sort(d.begin(), d.end());
    r.p99 = d[static_cast<std::size_t>(0.99 * double(d.size() - 1))];
    r.max = d.back();
    return r;
}

Result measure(const Args& a, const HeightField& opened, const std::string& name,
               const std::vector<std::string>& spacing)
{
    const fs::path dir = a.dir, nc = dir / (name + ".ngc"), cut = dir / (name + "_cut.exr");
    std::vector<std::string> mill = {"-q",
                                     "mill",
                                     a.relief,
                                     "--post",
                                     "linuxcnc",
                                     "--tool",
                                     a.tool,
                                     "--size-mm",
                                     text(a.size_mm),
                                     "--depth",
                                     text(a.depth),
                                     "--tolerance",
                                     text(a.tolerance),
                                     "-o",
                                     nc.string()};
    mill.insert(mill.end(), spacing.begin(), spacing.end());
    Result r;
    if (run(mill, dir / (name + ".txt")) != 0)
        return r;
    read_summary(dir / (name + ".txt"), r);
    const std::string stock =
        text(opened.width_mm()) + "x" + text(opened.height_mm()) + "x" + text(a.depth + 1);
    if (run({"-q", "simulate", nc.string(), "--tool", a.tool, "--stock", stock, "--pixel",
             text(opened.pixel()), "-o", cut.string()}) != 0)
        return r;
    const HeightField simulated = io::read_exr(cut);
    const Result s = compare(simulated, opened, 3.175);
    r.p99 = s.p99, r.max = s.max, r.mean_offset = s.mean_offset;
    std::printf("{\"bench\":\"scallop\",\"program\":\"%s\",\"p99_mm\":%.5f,\"max_mm\":%.5f,"
                "\"mean_mm\":%.5f,\"cut_m\":%.3f,\"estimated_min\":%.2f}\n",
                name.c_str(), r.p99, r.max, r.mean_offset, r.cut_m, r.minutes);
    std::fflush(stdout);
    return r;
}

} // namespace

int main(int argc, char** argv)
{
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string k = argv[i];
        auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
        if (k == "--size-mm")
            a.size_mm = std::stod(next());
        else if (k == "--depth")
            a.depth = std::stod(next());
        else if (k == "--tool")
            a.tool = next();
        else if (k == "--scallop")
            a.scallop = std::stod(next());
        else if (k == "--tolerance")
            a.tolerance = std::stod(next());
        else if (k == "--dir")
            a.dir = next();
        else
            a.relief = k;
    }
    if (a.relief.empty()) {
        std::fprintf(stderr, "usage: scallop_bench RELIEF.exr [--size-mm W] [--depth D] "
                             "[--tool SPEC] [--scallop H] [--tolerance T] [--dir DIR]\n");
        return 2;
    }
    fs::create_directories(a.dir);
    const fs::path open_path = fs::path(a.dir) / "opened.exr";
    if (run({"-q", "machinable", a.relief, "--tool", a.tool, "--size-mm", text(a.size_mm),
             "--depth", text(a.depth), "-o", open_path.string()}) != 0)
        return 1;
    HeightField opened = io::read_exr(open_path, std::nullopt, io::BackgroundHeights::kept);
    // machinable answers in the relief's own heights; mill places the relief
    // with its background (its lowest cells) at -depth. Placing the opening
    // by its top instead would be wrong by what the tool cannot reach of the
    // highest peak (about 0.09 mm on the armadillo): the floor is exact.
    const float floor = *std::min_element(opened.heights().begin(), opened.heights().end());
    for (float& v : opened.heights())
        v += static_cast<float>(-a.depth) - floor;
    const Result sc = measure(a, opened, "scallop", {"--scallop", text(a.scallop)});
    // Uniform rasters, coarse to fine, until one reaches the scallop program's p99.
    Result uniform;
    double stepover = 0.0, failed = 0.0;
    auto uniform_at = [&](double s) {
        const double mm = std::round(s * 1000) / 1000;
        return measure(a, opened, "uniform_" + text(mm), {"--stepover", text(mm)});
    };
    for (double s = 0.6; s >= 0.05; s *= 0.85) {
        const Result u = uniform_at(s);
        if (u.cut_m > 0 && u.p99 <= sc.p99) {
            uniform = u, stepover = s;
            break;
        }
        failed = s;
    }
    // The largest stepover that reaches it, within 1/40 of the last step.
    for (int k = 0; k < 3 && stepover > 0 && failed > stepover; ++k) {
        const double s = 0.5 * (stepover + failed);
        const Result u = uniform_at(s);
        if (u.cut_m > 0 && u.p99 <= sc.p99)
            uniform = u, stepover = s;
        else
            failed = s;
    }
    std::printf("{\"bench\":\"scallop\",\"scallop_mm\":%g,\"scallop_p99_mm\":%.5f,"
                "\"limit_mm\":%g,\"uniform_stepover_mm\":%.3f,\"uniform_p99_mm\":%.5f,"
                "\"scallop_cut_m\":%.3f,\"uniform_cut_m\":%.3f,\"length_ratio\":%.3f}\n",
                a.scallop, sc.p99, a.scallop + a.tolerance, stepover, uniform.p99, sc.cut_m,
                uniform.cut_m, sc.cut_m > 0 ? uniform.cut_m / sc.cut_m : 0.0);
    return 0;
}
