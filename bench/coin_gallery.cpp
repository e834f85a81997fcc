// The README's gallery picture of the medal example (issue 17): `basso run`
// of examples/medal_die.toml; one row of four panels: the composed coin face
// (relief.png), the toolpaths over the die, the coin the simulated die
// strikes (coin.png) and the die cut's deviation (blue = material left,
// red = gouge).
//
//   coin_gallery [OUT.png] [--dir DIR]     (default docs/example-medal-die.png)
//
// Prints one JSON line with the run's exit code and the output.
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

} // namespace

int main(int argc, char** argv)
{
    const fs::path examples = BASSO_SOURCE_EXAMPLES_DIR;
    const auto [out, dir] = gallery::parse_paths(
        argc, argv,
        {examples.parent_path() / "docs" / "example-medal-die.png", "coin_gallery_out"});
    fs::create_directories(dir);
    const int code = bench::run_basso({"-q", "run", (examples / "medal_die.toml").string(), "-o",
                                       (dir / "medal").string()})
                         .exit;
    if (code == 0) {
        Image row;
        for (const char* file : {"relief.png", "toolpath.png", "coin.png", "deviation.png"})
            row = basso::io::side_by_side(row, scaled(read_rgb(dir / "medal" / file), 300),
                                          row.width ? 4 : 0);
        basso::io::write_image_png(out, row);
    }
    std::printf("{\"bench\":\"coin_gallery\",\"exit\":%d,\"png\":\"%s\"}\n", code,
                out.string().c_str());
    return code;
}
