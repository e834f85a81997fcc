// coin_bench: composing a coin face (design::compose_coin): a 38 mm coin at
// 0.02 mm cells (1900 x 1900) with rim, beads, a dome portrait and two arc
// legends (issue 17's target: under 0.5 s).
//   coin_bench [--pixel MM] [--repeat N]
// One JSON line per run: seconds of the whole composition (the first run
// also opens the fonts through fontconfig), grid size, glyph count.
#include "basso/design/coin.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

using namespace basso;
using namespace basso::design;

namespace {

HeightField dome_portrait()
{
    const int n = 600;
    HeightField p(n, n, 0.05, 0.0f);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = (c - n / 2.0) / (0.45 * n), y = (r - n / 2.0) / (0.45 * n);
            const double q = 1 - x * x - y * y;
            p.set_foreground(r, c, q > 0);
            p.at(r, c) =
                q > 0
                    ? static_cast<float>(std::sqrt(q) + 0.05 * std::sin(20 * x) * std::cos(17 * y))
                    : 0.0f;
        }
    return p;
}

CoinSpec medal(double pixel)
{
    CoinSpec spec;
    spec.diameter_mm = 38;
    spec.pixel_mm = pixel;
    spec.rim = {1.6, 0.6, 20};
    spec.beads.diameter_mm = 0.5;
    spec.beads.spacing_mm = 0.8;
    spec.beads.height_mm = 0.3;
    spec.portrait = {22, 0.9};
    LegendSpec top;
    top.text = "RELIEF FROM ANY MODEL";
    top.radius_mm = 14.2;
    top.cap_height_mm = 2.4;
    top.letter_height_mm = 0.35;
    top.letter_spacing_mm = 0.2;
    LegendSpec bottom = top;
    bottom.text = "BASSO MMXXVI";
    bottom.direction = TextDirection::counterclockwise;
    bottom.angle_deg = 270;
    bottom.radius_mm = 12.0;
    spec.legends = {top, bottom};
    return spec;
}

} // namespace

int main(int argc, char** argv)
{
    double pixel = 0.02;
    int repeat = 3;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--pixel")
            pixel = std::atof(argv[i + 1]);
        else if (a == "--repeat")
            repeat = std::atoi(argv[i + 1]);
    }
    const HeightField portrait = dome_portrait();
    const CoinSpec spec = medal(pixel);
    CoinSpec plain = spec; // the same face without its legends: what the lettering costs
    plain.legends.clear();
    for (int run = 0; run < repeat; ++run) {
        const auto t = std::chrono::steady_clock::now();
        const CoinFace face = compose_coin(plain, portrait, "bench");
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
        std::printf("{\"bench\":\"coin_compose_no_legends\",\"run\":%d,\"pixel_mm\":%g,\"rows\":%d,"
                    "\"seconds\":%.4f}\n",
                    run, pixel, face.heights.rows(), s);
    }
    for (int run = 0; run < repeat; ++run) {
        const auto t = std::chrono::steady_clock::now();
        const std::clock_t cpu = std::clock(); // all threads
        const CoinFace face = compose_coin(spec, portrait, "bench");
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
        const double cpu_s = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
        std::size_t glyphs = 0;
        for (const auto& l : face.legends)
            glyphs += l.glyphs.size();
        std::printf(
            "{\"bench\":\"coin_compose\",\"run\":%d,\"pixel_mm\":%g,\"rows\":%d,\"cols\":%d,"
            "\"glyphs\":%zu,\"beads\":%zu,\"seconds\":%.4f,\"cpu_seconds\":%.4f}\n",
            run, pixel, face.heights.rows(), face.heights.cols(), glyphs, face.bead_centres.size(),
            s, cpu_s);
    }
    return 0;
}
