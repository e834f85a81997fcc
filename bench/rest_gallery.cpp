// The README's gallery picture of the plaque rest example (issue 14):
// `basso run` of examples/plaque_rest.toml without its rest operation
// (before) and with it (after); one row of four panels: the simulated cut
// and its deviation from the relief (blue = material left, red = gouge)
// before the tapered ball rest pass, then the same after it.
//
//   rest_gallery [OUT.png] [--dir DIR]     (default docs/example-plaque-rest.png)
//
// Prints one JSON line with the two runs' exit codes and the output.
#include "basso_process.hpp"

#include "basso/io/preview.hpp"
#include "gallery_png.hpp"

#include <png.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;
using basso::io::Image;

namespace {

using gallery::read_rgb;
using gallery::scaled;

std::string read_text(const fs::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

int main(int argc, char** argv)
{
    const fs::path examples = BASSO_SOURCE_EXAMPLES_DIR;
    const auto [out, dir] = gallery::parse_paths(
        argc, argv,
        {examples.parent_path() / "docs" / "example-plaque-rest.png", "rest_gallery_out"});
    fs::create_directories(dir);
    std::string after = read_text(examples / "plaque_rest.toml");
    for (const std::string key : {"mesh = \"", "tools = \""})
        after.insert(after.find(key) + key.size(), examples.string() + "/");
    const std::string before = after.substr(0, after.rfind("[[operation]]"));
    std::ofstream(dir / "before.toml") << before;
    std::ofstream(dir / "after.toml") << after;
    const int a = bench::run_basso({"-q", "run", (dir / "before.toml").string(), "-o",
                                    (dir / "before").string()})
                      .exit;
    const int b = bench::run_basso(
                      {"-q", "run", (dir / "after.toml").string(), "-o", (dir / "after").string()})
                      .exit;
    if (a == 0 && b == 0) {
        Image row;
        for (const char* run : {"before", "after"})
            for (const char* file : {"cut.png", "deviation.png"})
                row = basso::io::side_by_side(row, scaled(read_rgb(dir / run / file), 300),
                                              row.width ? 4 : 0);
        basso::io::write_image_png(out, row);
    }
    std::printf(
        "{\"bench\":\"rest_gallery\",\"before_exit\":%d,\"after_exit\":%d,\"png\":\"%s\"}\n", a, b,
        out.string().c_str());
    return a == 0 && b == 0 ? 0 : 1;
}
